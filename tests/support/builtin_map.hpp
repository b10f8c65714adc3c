#pragma once
// The built-in vehicle's curving map (default vehicle, standard grid), parsed once from the bytes
// compiled into the product: tests and benchmarks use it instead of building a map (seconds).
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "derail/monitor/builtin_curving_map.hpp"
#include "derail/monitor/curving_map.hpp"
#include "derail/monitor/curving_map_format.hpp"

namespace derail::test {

inline const monitor::CurvingMap& builtin_curving_map() {
  static const std::unique_ptr<monitor::CurvingMap> map = [] {
    auto m = std::make_unique<monitor::CurvingMap>();
    monitor::MapHeader header;
    const monitor::FormatStatus s =
        monitor::parse_curving_map(monitor::builtin::kCurvingMap, monitor::builtin::kCurvingMap_size, *m, header);
    if (s != monitor::FormatStatus::ok) {
      std::fprintf(stderr, "the built-in curving map does not parse: %s\n", monitor::to_string(s));
      std::abort();
    }
    return m;
  }();
  return *map;
}

}  // namespace derail::test
