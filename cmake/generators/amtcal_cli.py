"""The command line of every amtcal Python script (the generators here, tools/plots/): the exit codes
of README "Exit codes" (0 ok, 1 run failed, 2 bad input including usage errors, 128 + n on
signal n), as calib/cli/command_line.hpp gives them to the executables.

  ArgumentParser   argparse with a one-line usage error: "prog: reason (--help for usage)", exit 2
  input_file       argparse type: an existing readable file, not a directory (the C++ input-file rule)
  output_file      argparse type: a file to write, in an existing writable directory, not a directory
  BadInput         raised for a bad input file: one line "prog: message", exit 2
  run(main, prog)  sys.exit(main(argv)); BadInput or an OSError left over is one line and exit 2,
                   Ctrl-C 130
"""
import argparse
import os
import signal
import sys

EXIT_OK, EXIT_RUN_FAILED, EXIT_BAD_INPUT = 0, 1, 2


class BadInput(Exception):
    """A file the script cannot use; the message names it ("path: reason")."""


class ArgumentParser(argparse.ArgumentParser):
    def __init__(self, **kwargs):
        kwargs.setdefault("formatter_class", argparse.RawDescriptionHelpFormatter)
        super().__init__(**kwargs)

    def error(self, message):
        print(f"{self.prog}: {message} (--help for usage)", file=sys.stderr)
        sys.exit(EXIT_BAD_INPUT)


def input_file_problem(path):
    """Why path cannot be read as an input file ("is a directory", "cannot read: reason"), "" if it
    can: the messages of calib/formats/input_file.hpp."""
    if os.path.isdir(path):
        return "is a directory"
    try:
        with open(path, "rb"):
            return ""
    except OSError as e:
        return f"cannot read: {e.strerror}"


def input_file(path):
    why = input_file_problem(path)
    if why:
        raise argparse.ArgumentTypeError(f"{path}: {why}")
    return path


def output_file(path):
    if path == "":
        raise argparse.ArgumentTypeError("empty path")
    if os.path.isdir(path):
        raise argparse.ArgumentTypeError(f"{path}: is a directory")
    directory = os.path.dirname(path) or "."
    if not os.path.exists(directory):
        raise argparse.ArgumentTypeError(f"{path}: directory {directory} does not exist")
    if not os.path.isdir(directory):
        raise argparse.ArgumentTypeError(f"{path}: {directory} is not a directory")
    if not os.access(directory, os.W_OK | os.X_OK):
        raise argparse.ArgumentTypeError(f"{path}: cannot write in {directory}")
    return path


def run(main, prog):
    """Exits with main(sys.argv[1:]); what main did not handle becomes the convention's code."""
    try:
        code = main(sys.argv[1:])
    except BadInput as e:
        print(f"{prog}: {e}", file=sys.stderr)
        code = EXIT_BAD_INPUT
    except OSError as e:
        where = f"{e.filename}: " if e.filename else ""
        print(f"{prog}: {where}{e.strerror or e}", file=sys.stderr)
        code = EXIT_BAD_INPUT
    except KeyboardInterrupt:
        code = 128 + signal.SIGINT
    sys.exit(code)
