// scene.json and its JSON reader: values read back, walls moved in time, and every error naming
// the file and the key (or line and column) at fault.
#include "viz/scene_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "synthetic_output.hpp"
#include "viz/input_error.hpp"
#include "viz/json_reader.hpp"

namespace mesosph::viz {
namespace {

namespace fs = std::filesystem;

std::string parse_error(const std::string& text) {
  try {
    parse_json(text, "scene.json");
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(JsonReader, ValuesAndNesting) {
  const JsonValue root = parse_json(
      R"({"a": 1.5e2, "b": [true, false, null], "c": {"d": "x\"y\n"}, "e": [-0.25, 0, 3]})",
      "f.json");
  EXPECT_DOUBLE_EQ(root.at("a").number(), 150.0);
  EXPECT_TRUE(root.at("b").elements()[0].boolean());
  EXPECT_EQ(root.at("c").at("d").string(), "x\"y\n");
  EXPECT_EQ(root.at("e").numbers(3), (std::vector<double>{-0.25, 0.0, 3.0}));
  EXPECT_TRUE(root.has("a"));
  EXPECT_FALSE(root.has("z"));
}

TEST(JsonReader, ErrorsNameFileLineAndKey) {
  EXPECT_NE(parse_error("{\"a\": 1,\n \"b\": }").find("scene.json: line 2, column 7"),
            std::string::npos)
      << parse_error("{\"a\": 1,\n \"b\": }");
  EXPECT_NE(parse_error("{\"a\": 1} x").find("unexpected text"), std::string::npos);
  EXPECT_NE(parse_error("{\"a\": 1, \"a\": 2}").find("appears twice"), std::string::npos);
  EXPECT_NE(parse_error("{\"a\": 01}").find("leading zero"), std::string::npos);
  EXPECT_NE(parse_error("[1, 2").find("end of file"), std::string::npos);
  const JsonValue root = parse_json(R"({"walls": [{"from": [0, "1", 2]}]})", "scene.json");
  try {
    root.at("walls").elements()[0].at("from").numbers(3);
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("'walls[0].from[1]' must be a number"),
              std::string::npos)
        << error.what();
  }
  try {
    root.at("walls").elements()[0].at("to");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("missing 'walls[0].to'"), std::string::npos)
        << error.what();
  }
}

TEST(SceneFile, ReadsTheSyntheticSceneAndMovesTheGate) {
  testing::SyntheticRun run;
  run.dir = testing::scratch_directory("scene");
  write_synthetic_run(run);
  const SceneDescription scene = read_scene_file(run.dir / "scene.json");
  EXPECT_EQ(scene.case_name, "synthetic");
  EXPECT_EQ(scene.dimension, 2);
  EXPECT_DOUBLE_EQ(scene.spacing_m, 0.00625);
  EXPECT_DOUBLE_EQ(scene.column_height_m, 0.1);
  EXPECT_DOUBLE_EQ(scene.column_offset_m, 0.0) << "without the key the column is at the back wall";
  ASSERT_EQ(scene.walls.size(), 4u);
  const SceneWall& gate = scene.walls[2];
  EXPECT_EQ(gate.name, "gate");
  EXPECT_FALSE(gate.removed);
  EXPECT_TRUE(scene.walls[3].removed);
  EXPECT_DOUBLE_EQ(gate.at(0.25)[1][1], 0.1 + 0.25);
  EXPECT_DOUBLE_EQ(gate.at(-1.0)[1][1], 0.1) << "walls move only for t > 0";
  EXPECT_NEAR(scene.normalised_time(0.1), 0.1 / std::sqrt(0.1 / 9.81), 1e-12);
  fs::remove_all(run.dir);
}

TEST(SceneFile, TheColumnOffsetIsReadAndANegativeOneNamed) {
  const fs::path dir = testing::scratch_directory("scene_offset");
  const fs::path file = dir / "scene.json";
  const auto scene_with_offset = [](const std::string& offset) {
    return R"({"case": "c", "dimension": 2, "column_length_m": 0.1, "column_height_m": 0.1,
    "column_offset_m": )" +
           offset + R"(, "gravity_m_s2": 9.81, "spacing_m": 0.01,
    "domain_min": [0, 0, 0], "domain_max": [1, 1, 0], "walls": []})";
  };
  std::ofstream(file) << scene_with_offset("0.02");
  EXPECT_DOUBLE_EQ(read_scene_file(file).column_offset_m, 0.02);
  std::ofstream(file) << scene_with_offset("-0.01");
  try {
    read_scene_file(file);
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("'column_offset_m'"), std::string::npos)
        << error.what();
  }
  fs::remove_all(dir);
}

TEST(SceneFile, BadValuesNameTheKey) {
  const fs::path dir = testing::scratch_directory("scene_bad");
  const fs::path file = dir / "scene.json";
  std::ofstream(file) << R"({"case": "c", "dimension": 2, "column_length_m": 0.1,
    "column_height_m": 0.1, "gravity_m_s2": 9.81, "spacing_m": -1,
    "domain_min": [0, 0, 0], "domain_max": [1, 1, 0], "walls": []})";
  try {
    read_scene_file(file);
    FAIL();
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(file.string()), std::string::npos) << message;
    EXPECT_NE(message.find("spacing_m"), std::string::npos) << message;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mesosph::viz
