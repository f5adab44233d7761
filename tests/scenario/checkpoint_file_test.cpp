// The checkpoint file: what is written reads back bit for bit, and a file that is cut short, not
// a checkpoint, of another format version or damaged is refused with the file's name and the
// reason.
#include "solver/scenario/checkpoint_file.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "solver/scenario/binary_stream.hpp"
#include "solver/scenario/checkpoint_directory.hpp"
#include "solver/scenario/checkpoint_error.hpp"

namespace mesosph::scenario {
namespace {

Checkpoint sample() {
  Checkpoint c;
  c.header.dimension = 3;
  c.header.case_name = "cell500";
  c.header.case_hash = 0x0123456789abcdefull;
  c.header.step = 123456;
  c.header.time = -0.0031;
  c.header.threads = 2;
  BinaryWriter w;
  w.f64(std::numeric_limits<double>::denorm_min());
  w.f64(-0.0);
  w.f64(std::nan(""));
  w.numbers(std::vector<double>{1.0 / 3.0, 2e-308});
  w.text("series rows\n");
  c.sections["simulation"] = w.take();
  c.sections["empty"] = "";
  return c;
}

std::string message_of(std::string_view bytes) {
  try {
    decode_checkpoint(bytes, "run/checkpoints/0000000012.ckpt");
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "";
}

TEST(CheckpointFile, ReadsBackBitForBit) {
  const Checkpoint c = sample();
  const auto file = std::filesystem::temp_directory_path() / "mesosph_checkpoint_file.ckpt";
  write_checkpoint(file, c);
  const Checkpoint back = read_checkpoint(file);
  std::filesystem::remove(file);
  EXPECT_EQ(back.file, file.string());
  EXPECT_EQ(back.header.dimension, 3);
  EXPECT_EQ(back.header.case_name, "cell500");
  EXPECT_EQ(back.header.case_hash, 0x0123456789abcdefull);
  EXPECT_EQ(back.header.step, 123456u);
  EXPECT_EQ(back.header.time, -0.0031);
  EXPECT_EQ(back.header.threads, 2);
  EXPECT_EQ(back.sections, c.sections);
  BinaryReader r(back.section("simulation"), "x.ckpt", "simulation");
  EXPECT_EQ(r.f64(), std::numeric_limits<double>::denorm_min());
  EXPECT_TRUE(std::signbit(r.f64()));
  EXPECT_TRUE(std::isnan(r.f64()));
  std::vector<double> values;
  r.numbers(values);
  EXPECT_EQ(values, (std::vector<double>{1.0 / 3.0, 2e-308}));
  EXPECT_EQ(r.text(), "series rows\n");
  r.finish();
}

TEST(CheckpointFile, ChecksumInPiecesIsTheChecksumOfTheWhole) {
  std::string bytes(1000, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>(i * 37 + 11);
  const std::uint64_t whole = checkpoint_checksum(bytes);
  // Cuts that fall inside words, on word edges, and empty pieces.
  for (std::size_t first : {0u, 1u, 7u, 8u, 13u, 500u}) {
    for (std::size_t second : {0u, 3u, 8u, 21u}) {
      ChecksumStream s;
      const std::string_view v(bytes);
      s.add(v.substr(0, first));
      s.add(v.substr(first, second));
      s.add(v.substr(first + second));
      EXPECT_EQ(s.value(), whole) << first << " " << second;
    }
  }
  EXPECT_NE(checkpoint_checksum(std::string_view(bytes).substr(0, 999)), whole);
}

TEST(CheckpointFile, RefusesEveryTruncation) {
  const std::string bytes = encode_checkpoint(sample());
  // Every proper prefix: the end marker or the magic is missing.
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    const std::string m = message_of(std::string_view(bytes).substr(0, n));
    ASSERT_NE(m.find("run/checkpoints/0000000012.ckpt"), std::string::npos) << n;
    ASSERT_TRUE(m.find("truncated") != std::string::npos || m.find("magic") != std::string::npos)
        << n << ": " << m;
  }
}

TEST(CheckpointFile, RefusesWrongMagicVersionAndDamage) {
  std::string bytes = encode_checkpoint(sample());
  std::string other = bytes;
  other[0] = 'X';
  EXPECT_NE(message_of(other).find("wrong magic"), std::string::npos) << message_of(other);

  other = bytes;
  other[8] = static_cast<char>(checkpoint_format_version + 1);  // the version follows the magic
  const std::string expected = "format version " + std::to_string(checkpoint_format_version + 1) +
                               ", this mesosph reads versions " +
                               std::to_string(oldest_readable_checkpoint_version) + " to " +
                               std::to_string(checkpoint_format_version);
  EXPECT_NE(message_of(other).find(expected), std::string::npos) << message_of(other);
  other[8] = static_cast<char>(oldest_readable_checkpoint_version - 1);
  EXPECT_NE(message_of(other).find("format version " +
                                   std::to_string(oldest_readable_checkpoint_version - 1)),
            std::string::npos)
      << message_of(other);

  other = bytes;
  other[other.size() / 2] ^= 0x10;
  EXPECT_NE(message_of(other).find("damaged"), std::string::npos) << message_of(other);
}

TEST(CheckpointFile, MissingSectionNamesTheFile) {
  Checkpoint c = decode_checkpoint(encode_checkpoint(sample()), "dir/0000000001.ckpt");
  try {
    c.section("material");
    FAIL();
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("dir/0000000001.ckpt"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("'material'"), std::string::npos);
  }
}

TEST(CheckpointFile, SectionReaderRefusesToReadPastItsEnd) {
  BinaryWriter w;
  w.numbers(std::vector<double>(4, 1.0));
  std::string bytes = w.take();
  bytes.resize(bytes.size() - 1);
  BinaryReader r(bytes, "f.ckpt", "section simulation");
  std::vector<double> values;
  try {
    r.numbers(values);
    FAIL();
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("f.ckpt: section simulation: truncated"),
              std::string::npos)
        << e.what();
  }
}

TEST(CheckpointDirectory, KeepsTheNewestAndPicksTheNewestReadable) {
  const auto run = std::filesystem::temp_directory_path() / "mesosph_checkpoint_directory";
  std::filesystem::remove_all(run);
  std::filesystem::create_directories(checkpoint_directory(run));
  for (std::uint64_t step : {5u, 40u, 300u, 2000u}) {
    Checkpoint c = sample();
    c.header.step = step;
    write_checkpoint(checkpoint_path(run, step), c);
  }
  // A killed writer's temporary (its process has ended) and a foreign file.
  const pid_t killed = fork();
  if (killed == 0) _exit(0);
  waitpid(killed, nullptr, 0);
  const std::string temporary = ".0000009999.tmp" + std::to_string(killed) + ".ckpt";
  std::ofstream(checkpoint_directory(run) / temporary) << "half";
  std::ofstream(checkpoint_directory(run) / "notes.txt") << "mine";
  EXPECT_EQ(checkpoint_path(run, 40).filename(), "0000000040.ckpt");
  prune_checkpoints(run, 3);
  const auto files = list_checkpoints(run);
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].filename(), "0000002000.ckpt");
  EXPECT_EQ(files[2].filename(), "0000000040.ckpt");
  EXPECT_FALSE(std::filesystem::exists(checkpoint_directory(run) / temporary));
  EXPECT_TRUE(std::filesystem::exists(checkpoint_directory(run) / "notes.txt"));

  // The newest one damaged: the next one is taken and the skip is reported with its reason.
  std::filesystem::resize_file(files[0], 100);
  const NewestCheckpoint newest = newest_valid_checkpoint(run);
  EXPECT_EQ(newest.checkpoint.header.step, 300u);
  ASSERT_EQ(newest.skipped.size(), 1u);
  EXPECT_NE(newest.skipped[0].find("0000002000.ckpt: truncated"), std::string::npos)
      << newest.skipped[0];
  std::filesystem::remove_all(run);
}

}  // namespace
}  // namespace mesosph::scenario
