#include "dbc_parser.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <sstream>

#include "derail/can/frame_set.hpp"

namespace derail::can::test {

namespace {
const std::regex kBo(R"re(^BO_\s+(\d+)\s+(\w+)\s*:\s*(\d+)\s+(\w+)\s*$)re");
const std::regex kSg(
    R"re(^\s+SG_\s+(\w+)(?:\s+\w+)?\s*:\s*(\d+)\|(\d+)@([01])([+-])\s*\(([^,]+),([^)]+)\)\s*\[([^|\]]+)\|([^\]]+)\]\s*"([^"]*)"\s*(.*?)\s*$)re");
const std::regex kBaDataId(R"re(^BA_\s+"E2EDataId"\s+BO_\s+(\d+)\s+(\d+)\s*;\s*$)re");
const std::regex kBu(R"re(^BU_\s*:(.*)$)re");

bool close(double a, double b) { return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)}); }
}  // namespace

std::string read_text_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

DbcFile parse_dbc(std::string_view text) {
  DbcFile dbc;
  std::istringstream in{std::string(text)};
  std::string line;
  DbcMessage* current = nullptr;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::smatch m;
    if (line.rfind("BO_ ", 0) == 0) {
      if (!std::regex_match(line, m, kBo)) {
        dbc.errors.push_back(line);
        current = nullptr;
        continue;
      }
      dbc.messages.push_back({.id = static_cast<std::uint32_t>(std::stoul(m[1])),
                              .name = m[2],
                              .dlc = static_cast<unsigned>(std::stoul(m[3])),
                              .sender = m[4],
                              .e2e_data_id = -1,
                              .signals = {}});
      current = &dbc.messages.back();
    } else if (line.find("SG_ ") != std::string::npos && line.rfind(" ", 0) == 0) {
      if (current == nullptr || !std::regex_match(line, m, kSg)) {
        dbc.errors.push_back(line);
        continue;
      }
      current->signals.push_back({.name = m[1],
                                  .start_bit = static_cast<unsigned>(std::stoul(m[2])),
                                  .length = static_cast<unsigned>(std::stoul(m[3])),
                                  .little_endian = m[4] == "1",
                                  .is_signed = m[5] == "-",
                                  .factor = std::stod(m[6]),
                                  .offset = std::stod(m[7]),
                                  .min = std::stod(m[8]),
                                  .max = std::stod(m[9]),
                                  .unit = m[10],
                                  .receivers = m[11]});
    } else {
      current = nullptr;
      if (line.rfind("BA_ \"E2EDataId\"", 0) == 0) {
        if (!std::regex_match(line, m, kBaDataId)) {
          dbc.errors.push_back(line);
          continue;
        }
        const auto id = static_cast<std::uint32_t>(std::stoul(m[1]));
        bool found = false;
        for (DbcMessage& msg : dbc.messages) {
          if (msg.id == id) {
            msg.e2e_data_id = std::stoi(m[2]);
            found = true;
          }
        }
        if (!found) dbc.errors.push_back(line);
      } else if (std::regex_match(line, m, kBu)) {
        std::istringstream nodes{m[1].str()};
        std::string node;
        while (nodes >> node) dbc.nodes.push_back(node);
      }
    }
  }
  return dbc;
}

std::vector<std::string> compare_with_frame_set(const DbcFile& dbc) {
  std::vector<std::string> diffs;
  for (const std::string& e : dbc.errors) diffs.push_back("unparsed DBC line: " + e);
  for (const DbcMessage& dm : dbc.messages) {
    if (find_message(dm.id) == nullptr) {
      diffs.push_back(fmt::format("DBC message {} (0x{:X}) is not in the codec", dm.name, dm.id));
    }
  }
  for (const MessageDescriptor& cm : kFrameSet) {
    const DbcMessage* dm = nullptr;
    for (const DbcMessage& candidate : dbc.messages) {
      if (candidate.id == cm.id) dm = &candidate;
    }
    if (dm == nullptr) {
      diffs.push_back(fmt::format("codec message {} (0x{:X}) is not in the DBC", cm.name, cm.id));
      continue;
    }
    const std::string where = fmt::format("0x{:X} {}", cm.id, cm.name);
    if (dm->name != cm.name) diffs.push_back(fmt::format("{}: DBC name {}", where, dm->name));
    if (dm->dlc != cm.dlc) diffs.push_back(fmt::format("{}: DBC DLC {} vs {}", where, dm->dlc, cm.dlc));
    if (dm->sender != cm.sender) diffs.push_back(fmt::format("{}: DBC sender {} vs {}", where, dm->sender, cm.sender));
    if (dm->e2e_data_id != cm.e2e_data_id)
      diffs.push_back(fmt::format("{}: DBC E2EDataId {} vs 0x{:X}", where, dm->e2e_data_id, cm.e2e_data_id));
    if (dm->signals.size() != cm.signals.size())
      diffs.push_back(fmt::format("{}: DBC has {} signals, codec {}", where, dm->signals.size(), cm.signals.size()));
    for (std::size_t i = 0; i < cm.signals.size() && i < dm->signals.size(); ++i) {
      const SignalDescriptor& c = cm.signals[i];
      const DbcSignal& d = dm->signals[i];
      const std::string sw = fmt::format("{}.{}", where, c.name);
      if (d.name != c.name) diffs.push_back(fmt::format("{}: DBC signal #{} is {}", sw, i, d.name));
      if (d.start_bit != c.start_bit || d.length != c.length)
        diffs.push_back(fmt::format("{}: DBC {}|{} vs codec {}|{}", sw, d.start_bit, d.length, c.start_bit, c.length));
      if (!d.little_endian) diffs.push_back(sw + ": DBC byte order is not Intel (@1)");
      if (d.is_signed != c.is_signed) diffs.push_back(sw + ": signedness differs");
      if (!close(d.factor, c.factor) || !close(d.offset, c.offset))
        diffs.push_back(fmt::format("{}: DBC ({},{}) vs codec ({},{})", sw, d.factor, d.offset, c.factor, c.offset));
      if (!close(d.min, c.min) || !close(d.max, c.max))
        diffs.push_back(fmt::format("{}: DBC [{}|{}] vs codec [{}|{}]", sw, d.min, d.max, c.min, c.max));
      if (d.unit != c.unit) diffs.push_back(fmt::format("{}: DBC unit \"{}\" vs \"{}\"", sw, d.unit, c.unit));
    }
  }
  return diffs;
}

}  // namespace derail::can::test
