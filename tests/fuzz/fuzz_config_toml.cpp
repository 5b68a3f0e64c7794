// libFuzzer target: the TOML reader of every job config and scenario (ConfigFile: toml++ and
// the typed, range-checked accessors). The input is parsed, then its tables are read through
// every accessor kind under the keys the shipped configs use; each must return a value in
// range or throw InputError naming the file.
#include <cmath>
#include <string>
#include <vector>

#include "amtcal/calib/formats/config.hpp"
#include "fuzz_input_common.hpp"

namespace {

using amtcal::calib::ConfigTable;
using amtcal::calib::InputError;
using amtcal::fuzz::check;

const std::vector<std::string> kKeys{"seed",    "population", "generations",           "t1_ms",     "name",  "kind",
                                     "threads", "from_gear",  "input_shaft_speed_rpm", "algorithm", "seeds", "shifts"};

/// Every accessor on every key, each failure an InputError; then every sub-table.
void walk(ConfigTable& t, int depth) {
  for (const std::string& k : kKeys) {
    const auto attempt = [](auto read) {
      try {
        read();
      } catch (const InputError&) {
      }
    };
    attempt([&] { check(std::isfinite(t.number_or(k, 0.0, {-1e6, 1e6}))); });
    attempt([&] {
      const auto v = t.integer_or(k, 0, -5, 5);
      check(v >= -5 && v <= 5);
    });
    attempt([&] { (void)t.string_or(k, "", {"a", "kind", "mlia-gp-hm"}); });
    attempt([&] { (void)t.boolean_or(k, false); });
    attempt([&] { check(t.numbers(k, {0.0, 1e4}, 1, 4).size() <= 4); });
    attempt([&] { check(t.integers(k, 0, 100, 0, 3).size() <= 3); });
    attempt([&] { (void)t.strings(k, {}, 1, 8); });
    if (depth < 3) {
      attempt([&] {
        for (ConfigTable& sub : t.tables(k)) walk(sub, depth + 1);
      });
      attempt([&] {
        if (auto sub = t.optional_table(k)) walk(*sub, depth + 1);
      });
    }
  }
  try {
    t.finish();
  } catch (const InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  amtcal::fuzz::read_untrusted(data, size, "fuzz.toml", [](const std::string& text, const std::string& name) {
    amtcal::calib::ConfigFile f = amtcal::calib::ConfigFile::parse(text, name);
    walk(f.root(), 0);
    for (const char* top : {"tune", "optimize", "compare", "campaign", "scenario", "bench", "shift"}) {
      try {
        if (auto sub = f.root().optional_table(top)) walk(*sub, 1);
      } catch (const InputError&) {
      }
    }
  });
  return 0;
}
