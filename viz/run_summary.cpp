#include "viz/run_summary.hpp"

#include "viz/json_reader.hpp"

namespace mesosph::viz {

RunSummary read_run_summary(const std::filesystem::path& file) {
  const JsonValue root = read_json_file(file);
  return {root.at("case").string(), root.at("L_norm").number(), root.at("L_bulk_norm").number(),
          root.at("H_norm").number()};
}

}  // namespace mesosph::viz
