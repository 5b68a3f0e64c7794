// A DBC reader for the tests that check C++ message tables against their DBC file
// (tests/tcu/test_can_dbc_tables.cpp for the TCU bus, tests/bus/test_bench_io_dbc.cpp for the
// bench I/O): messages (BO_), signals (SG_), message, signal and network attributes (BA_) and
// value tables (VAL_). gtest assertions report what it cannot read.
#ifndef AMTCAL_TEST_DBC_FILE_HPP
#define AMTCAL_TEST_DBC_FILE_HPP

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <vector>

namespace amtcal::test {

struct DbcSignal {
  std::string name;
  int start = 0;
  int length = 0;
  bool motorola = false;
  bool is_signed = false;
  double factor = 0, offset = 0, minimum = 0, maximum = 0;
  std::map<std::string, long> attributes;  ///< BA_ ... SG_ (e.g. GenSigStartValue)
};

struct DbcMessage {
  uint32_t id = 0;
  std::string name;
  int dlc = 0;
  std::string sender;
  std::vector<DbcSignal> signals;
  std::map<std::string, long> attributes;
};

struct Dbc {
  std::vector<DbcMessage> messages;
  std::map<std::string, std::string> network_attributes;
  std::map<std::string, std::map<long, std::string>> value_tables;  ///< signal -> raw -> name
};

inline Dbc parse_dbc(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << "cannot open " << path;
  Dbc dbc;
  const std::regex bo(R"re(^BO_\s+(\d+)\s+(\w+)\s*:\s*(\d+)\s+(\w+))re");
  const std::string num = "([-0-9.eE+]+)";
  const std::regex sg(R"re(^\s+SG_\s+(\w+)\s*:\s*(\d+)\|(\d+)@([01])([+-])\s*)re" + ("\\(" + num + "," + num + "\\)") +
                      ("\\s*\\[" + num + "\\|" + num + "\\]"));
  const std::regex ba_bo(R"re(^BA_\s+"(\w+)"\s+BO_\s+(\d+)\s+(-?\d+)\s*;)re");
  const std::regex ba_sg(R"re(^BA_\s+"(\w+)"\s+SG_\s+(\d+)\s+(\w+)\s+(-?\d+)\s*;)re");
  const std::regex ba_net(R"re(^BA_\s+"(\w+)"\s+([^ ;]+)\s*;)re");
  const std::regex val(R"re(^VAL_\s+\d+\s+(\w+)\s+(.*);)re");
  const std::regex val_entry(R"re((-?\d+)\s+"([^"]*)")re");
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, bo)) {
      DbcMessage msg;
      msg.id = static_cast<uint32_t>(std::stoul(m[1]));
      msg.name = m[2];
      msg.dlc = std::stoi(m[3]);
      msg.sender = m[4];
      dbc.messages.push_back(msg);
    } else if (std::regex_search(line, m, sg)) {
      EXPECT_FALSE(dbc.messages.empty()) << "SG_ before BO_: " << line;
      DbcSignal s;
      s.name = m[1];
      s.start = std::stoi(m[2]);
      s.length = std::stoi(m[3]);
      s.motorola = (m[4] == "0");
      s.is_signed = (m[5] == "-");
      s.factor = std::stod(m[6]);
      s.offset = std::stod(m[7]);
      s.minimum = std::stod(m[8]);
      s.maximum = std::stod(m[9]);
      dbc.messages.back().signals.push_back(s);
    } else if (std::regex_search(line, m, ba_bo)) {
      const uint32_t id = static_cast<uint32_t>(std::stoul(m[2]));
      bool found = false;
      for (DbcMessage& msg : dbc.messages) {
        if (msg.id == id) {
          msg.attributes[m[1]] = std::stol(m[3]);
          found = true;
        }
      }
      EXPECT_TRUE(found) << "attribute for unknown message: " << line;
    } else if (std::regex_search(line, m, ba_sg)) {
      const uint32_t id = static_cast<uint32_t>(std::stoul(m[2]));
      bool found = false;
      for (DbcMessage& msg : dbc.messages) {
        for (DbcSignal& s : msg.signals) {
          if (msg.id == id && s.name == m[3].str()) {
            s.attributes[m[1]] = std::stol(m[4]);
            found = true;
          }
        }
      }
      EXPECT_TRUE(found) << "attribute for unknown signal: " << line;
    } else if (std::regex_search(line, m, ba_net)) {
      dbc.network_attributes[m[1]] = m[2];
    } else if (std::regex_search(line, m, val)) {
      const std::string entries = m[2];
      auto& table = dbc.value_tables[m[1]];
      for (std::sregex_iterator it(entries.begin(), entries.end(), val_entry), end; it != end; ++it) {
        table[std::stol((*it)[1])] = (*it)[2];
      }
    } else if (line.rfind(" SG_ ", 0) == 0) {  // an SG_ line the pattern could not read
      ADD_FAILURE() << "unparsed signal line: " << line;
    }
  }
  return dbc;
}

inline long attribute(const DbcSignal& s, const std::string& name, long default_value) {
  const auto it = s.attributes.find(name);
  return (it == s.attributes.end()) ? default_value : it->second;
}

inline long attribute(const DbcMessage& m, const std::string& name, long default_value) {
  const auto it = m.attributes.find(name);
  return (it == m.attributes.end()) ? default_value : it->second;
}

}  // namespace amtcal::test

#endif  // AMTCAL_TEST_DBC_FILE_HPP
