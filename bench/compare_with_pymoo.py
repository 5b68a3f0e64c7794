#!/usr/bin/env python3
"""amtcal's NSGA-II and SPEA2 against pymoo's, at equal evaluations on the standard benchmarks.

Runs `amtcal-calib compare` and pymoo (the project virtual environment's pinned version) on the
same problems, population, evaluation budget and seeds, and prints the median hypervolume of
each (reference point 1.1 in every objective, as docs/MOO.md). With --min-ratio it exits 1 when
an amtcal median falls below that fraction of pymoo's. Bad arguments exit 2.

  .venv/bin/python3 bench/compare_with_pymoo.py --amtcal-calib build/bin/amtcal-calib \\
      --problems zdt1 zdt2 zdt3 dtlz2 --seeds 11
"""
import argparse
import csv
import os
import statistics
import subprocess
import sys
import tempfile

import numpy as np
from pymoo.algorithms.moo.nsga2 import NSGA2
from pymoo.algorithms.moo.spea2 import SPEA2
from pymoo.indicators.hv import HV
from pymoo.optimize import minimize
from pymoo.problems import get_problem

# amtcal's benchmark sizes (calib/opt/benchmark_problems): ZDT with 30 variables, DTLZ2 with 12
# variables and 3 objectives.
PROBLEMS = {
    "zdt1": lambda: get_problem("zdt1"),
    "zdt2": lambda: get_problem("zdt2"),
    "zdt3": lambda: get_problem("zdt3"),
    "dtlz2": lambda: get_problem("dtlz2", n_var=12, n_obj=3),
}
ALGORITHMS = {  # amtcal key -> (amtcal's name in compare.csv, pymoo constructor)
    "nsga2": ("NSGA-II", lambda pop: NSGA2(pop_size=pop)),
    "spea2": ("SPEA2", lambda pop: SPEA2(pop_size=pop)),
}


def amtcal_hypervolumes(exe, problems, algorithms, seeds, population, evaluations):
    with tempfile.TemporaryDirectory() as tmp:
        config = os.path.join(tmp, "compare.toml")
        with open(config, "w") as f:
            f.write("[compare]\n")
            f.write("problems = [%s]\n" % ", ".join('"%s"' % p for p in problems))
            f.write("algorithms = [%s]\n" % ", ".join('"%s"' % a for a in algorithms))
            f.write("seeds = [%s]\n" % ", ".join(str(s) for s in seeds))
            f.write("population = %d\nmutation = \"one-over-n\"\nequal_evaluations = %d\n" % (population, evaluations))
        out = os.path.join(tmp, "out")
        run = subprocess.run([exe, "compare", "--config", config, "--out", out], capture_output=True, text=True)
        if run.returncode != 0:
            sys.exit("compare_with_pymoo: %s compare failed (exit %d): %s" % (exe, run.returncode, run.stderr.strip()))
        hv = {}
        with open(os.path.join(out, "compare.csv")) as f:
            for row in csv.DictReader(line for line in f if not line.startswith("#")):
                hv.setdefault((row["algorithm"], row["problem"]), []).append(float(row["hypervolume"]))
        return hv


def pymoo_hypervolumes(problem, algorithm, seeds, population, evaluations):
    p = PROBLEMS[problem]()
    indicator = HV(ref_point=np.full(p.n_obj, 1.1))
    make = ALGORITHMS[algorithm][1]
    return [indicator(minimize(p, make(population), ("n_eval", evaluations), seed=s, verbose=False).F) for s in seeds]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--amtcal-calib", required=True, help="the amtcal-calib executable")
    ap.add_argument("--problems", nargs="+", default=["zdt1", "zdt2", "zdt3", "dtlz2"], choices=sorted(PROBLEMS))
    ap.add_argument("--algorithms", nargs="+", default=["nsga2", "spea2"], choices=sorted(ALGORITHMS))
    ap.add_argument("--seeds", type=int, default=11, help="seeds 1..N (default 11)")
    ap.add_argument("--population", type=int, default=100)
    ap.add_argument("--evaluations", type=int, default=10000)
    ap.add_argument("--min-ratio", type=float, help="exit 1 if an amtcal median < this times pymoo's")
    args = ap.parse_args()  # argparse exits 2 on a usage error
    if args.seeds < 1 or args.population < 4 or args.evaluations < args.population:
        ap.error("need --seeds >= 1, --population >= 4 and --evaluations >= --population")
    if not os.access(args.amtcal_calib, os.X_OK):
        ap.error("--amtcal-calib %s: not an executable" % args.amtcal_calib)
    seeds = list(range(1, args.seeds + 1))
    ours = amtcal_hypervolumes(args.amtcal_calib, args.problems, args.algorithms, seeds, args.population,
                               args.evaluations)
    print("median hypervolume over seeds 1-%d, %d evaluations, population %d, reference point 1.1"
          % (args.seeds, args.evaluations, args.population))
    print("%-8s %-8s %10s %10s %8s" % ("problem", "algorithm", "amtcal", "pymoo", "ratio"))
    short = []
    for problem in args.problems:
        for algorithm in args.algorithms:
            name = ALGORITHMS[algorithm][0]
            a = statistics.median(ours[(name, problem)])
            p = statistics.median(pymoo_hypervolumes(problem, algorithm, seeds, args.population, args.evaluations))
            print("%-8s %-8s %10.4f %10.4f %8.3f" % (problem, name, a, p, a / p), flush=True)
            if args.min_ratio is not None and a < args.min_ratio * p:
                short.append("%s %s: %.4f < %.3f x %.4f" % (problem, name, a, args.min_ratio, p))
    if short:
        print("compare_with_pymoo: below the ratio: " + "; ".join(short), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
