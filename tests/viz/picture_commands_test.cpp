// The picture commands' contract on the command line: exit 0 with the pictures written, exit 2
// with the file (and array) named and nothing written on bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "synthetic_output.hpp"
#include "tests/support/mesosph_binary.hpp"

namespace mesosph::viz {
namespace {

namespace fs = std::filesystem;

using Outcome = mesosph::testing::MesosphOutcome;

// The log lies beside `dir`, named after it.
Outcome mesosph(const std::string& arguments, const fs::path& dir) {
  return mesosph::testing::run_mesosph_captured(
      arguments, dir.parent_path() / (dir.filename().string() + ".log"));
}

TEST(PictureCommands, RenderWritesTheChosenFrames) {
  testing::SyntheticRun run;
  run.dir = testing::scratch_directory("cli_render");
  write_synthetic_run(run);
  const Outcome outcome = mesosph(
      "render " + run.dir.string() + " --size 320x180 --times 0.1 --field pressure", run.dir);
  EXPECT_EQ(outcome.code, 0) << outcome.output;
  EXPECT_TRUE(fs::exists(run.dir / "frames" / "frame_0002.png")) << outcome.output;
  EXPECT_FALSE(fs::exists(run.dir / "frames" / "frame_0000.png"));
  fs::remove_all(run.dir);
}

TEST(PictureCommands, RenderBadInputExitsTwoNamingTheFile) {
  testing::SyntheticRun run;
  run.dir = testing::scratch_directory("cli_render_bad");
  testing::SyntheticFields fields;
  fields.with_active_fraction = false;
  write_synthetic_run(run, fields);

  Outcome outcome = mesosph("render " + run.dir.string() + " --field active", run.dir);
  EXPECT_EQ(outcome.code, 2) << outcome.output;
  EXPECT_NE(outcome.output.find("active_fraction"), std::string::npos) << outcome.output;
  EXPECT_NE(outcome.output.find("particles_000000.vtp"), std::string::npos) << outcome.output;
  EXPECT_FALSE(fs::exists(run.dir / "frames"));

  outcome = mesosph("render " + (run.dir / "absent").string(), run.dir);
  EXPECT_EQ(outcome.code, 2) << outcome.output;
  EXPECT_NE(outcome.output.find("absent"), std::string::npos) << outcome.output;

  outcome = mesosph("render " + run.dir.string() + " --field density", run.dir);
  EXPECT_EQ(outcome.code, 2) << outcome.output;
  EXPECT_NE(outcome.output.find("density"), std::string::npos) << outcome.output;

  outcome = mesosph("render " + run.dir.string() + " --size 641x360 --video", run.dir);
  EXPECT_EQ(outcome.code, 2) << outcome.output;
  EXPECT_NE(outcome.output.find("even"), std::string::npos) << outcome.output;
  EXPECT_FALSE(fs::exists(run.dir / "frames"));
  EXPECT_FALSE(fs::exists(run.dir / "collapse.mp4"));
  fs::remove_all(run.dir);
}

// A case without particle files (output.particles = false) cannot be rendered after its run:
// `run --frames` says so before the run, with exit 2 and nothing written.
TEST(PictureCommands, RunFramesOfACaseWithoutParticleFilesIsRefusedBeforeTheRun) {
  const fs::path out = testing::scratch_directory("cli_run_frames") / "out";
  const std::string run = "run " MESOSPH_CASES_DIR "/validation/incline_block.toml --out " +
                          out.string() + " --threads 1";
  for (const char* flags : {" --frames", " --frames --video"}) {
    const Outcome outcome = mesosph(run + flags, out);
    EXPECT_EQ(outcome.code, 2) << outcome.output;
    EXPECT_NE(outcome.output.find("incline_block.toml: output.particles: false"), std::string::npos)
        << outcome.output;
    EXPECT_FALSE(fs::exists(out)) << flags;
  }
  fs::remove_all(out.parent_path());
}

}  // namespace
}  // namespace mesosph::viz

namespace mesosph::viz {
namespace {

TEST(PictureCommands, MesoWritesItsPicturesOrExitsTwo) {
  testing::SyntheticRun run;
  run.dir = testing::scratch_directory("cli_meso");
  write_synthetic_run(run);
  Outcome outcome = mesosph("meso " + run.dir.string(), run.dir);
  EXPECT_EQ(outcome.code, 2) << outcome.output;
  EXPECT_NE(outcome.output.find("meso"), std::string::npos) << outcome.output;

  write_synthetic_meso(run);
  outcome = mesosph("meso " + run.dir.string(), run.dir);
  EXPECT_EQ(outcome.code, 0) << outcome.output;
  for (const char* name : {"sigma_n.png", "sigma_t.png", "probes.png"})
    EXPECT_TRUE(fs::is_regular_file(run.dir / "meso" / name)) << name;
  fs::remove_all(run.dir);
}

}  // namespace
}  // namespace mesosph::viz

namespace mesosph::viz {
namespace {

TEST(PictureCommands, FigureWritesTheFileOrExitsTwoNamingTheInput) {
  testing::SyntheticRun run;
  run.dir = testing::scratch_directory("cli_figure");
  write_synthetic_run(run);
  const fs::path out = run.dir / "fig17.png";
  Outcome outcome =
      mesosph("figure 17 --from " + run.dir.string() + " --out " + out.string(), run.dir);
  EXPECT_EQ(outcome.code, 2) << outcome.output;
  EXPECT_NE(outcome.output.find("series.csv"), std::string::npos) << outcome.output;
  EXPECT_FALSE(fs::exists(out));

  std::ofstream(run.dir / "series.csv")
      << "t,t_norm,front_x,height,L_norm,H_norm,kinetic_energy,active_fraction,step,dt,"
         "closest_pair,bulk_front_x,L_bulk_norm\n"
      << "0,0,0.1,0.1,0,1,0,1,0,1e-6,1,0.1,0\n0.1,1,0.15,0.09,0.5,0.9,0,1,10,1e-6,1,0.14,0.4\n";
  outcome =
      mesosph("figure 17 --from " + run.dir.string() + " --out " + out.string() + " --size 600x400",
              run.dir);
  EXPECT_EQ(outcome.code, 0) << outcome.output;
  EXPECT_TRUE(fs::is_regular_file(out)) << outcome.output;

  outcome = mesosph("figure 14 --from " + run.dir.string() + " --out " + out.string(), run.dir);
  EXPECT_EQ(outcome.code, 2) << outcome.output;
  EXPECT_NE(outcome.output.find("15 ... 20"), std::string::npos) << outcome.output;

  outcome = mesosph("figure 16 --from " + run.dir.string() + " --out " + out.string(), run.dir);
  EXPECT_EQ(outcome.code, 2) << outcome.output;
  EXPECT_NE(outcome.output.find("summary.json"), std::string::npos) << outcome.output;

  outcome = mesosph("figure 15 --from " + (run.dir / "absent").string() + " --out " +
                        (run.dir / "fig15.png").string(),
                    run.dir);
  EXPECT_EQ(outcome.code, 2) << outcome.output;
  EXPECT_NE(outcome.output.find("absent"), std::string::npos) << outcome.output;
  EXPECT_FALSE(fs::exists(run.dir / "fig15.png"));
  fs::remove_all(run.dir);
}

}  // namespace
}  // namespace mesosph::viz
