#pragma once
// One checkpoint file: a header that says what it belongs to, then named sections of state, then
// a checksum of everything before it.
//
//   "MESOCKPT"                 8 bytes, the magic
//   version                    u32 (checkpoint_format_version)
//   dimension                  u32 (2 or 3)
//   case name                  u64 length + bytes
//   case hash                  u64, FNV-1a of the resolved case text (CaseConfig::resolved_text)
//   step, time                 u64, f64: where the run stood
//   threads                    u32: OpenMP threads of the run that wrote it
//   section count              u32, then per section: name (u64 length + bytes), u64 length, bytes
//   checksum                   u64, checkpoint_checksum of every byte above
//   "CKPT-END"                 8 bytes
//
// Everything is little-endian; doubles are stored bit for bit.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace mesosph::scenario {

// 2: the particles' material frame holds R of F under Green-Naghdi as well (identity in version 1).
// 3: the simulation section ends with the material's positions at its last neighbour search.
// 4: the loop state holds the bulk front.
// 5: each RVE holds the waits of its blocks of meso-structures, and the material their counters.
// 6: each RVE holds its volumetric strain (its void ratio, where meso-structures are born).
// 7: the loop state's last output holds the stress-free share of the mass.
inline constexpr std::uint32_t checkpoint_format_version = 7;
// An older file's last output lacks the stress-free share: not read.
inline constexpr std::uint32_t oldest_readable_checkpoint_version = 7;

struct CheckpointHeader {
  std::uint32_t version = checkpoint_format_version;
  int dimension = 2;
  std::string case_name;
  std::uint64_t case_hash = 0;
  std::uint64_t step = 0;
  double time = 0.0;  // s since release (negative while settling)
  int threads = 1;
};

struct Checkpoint {
  CheckpointHeader header;
  std::map<std::string, std::string> sections;
  std::string file;  // where it was read from (for messages)

  // The named section; throws CheckpointError naming the file when it is missing.
  const std::string& section(const std::string& name) const;
};

// FNV-1a, 64 bits, of the bytes: the case hash.
std::uint64_t fnv1a64(std::string_view bytes);
// FNV-1a taken over 8-byte words (the tail bytes one by one): eight times fewer multiplications
// for a file of hundreds of MB. Finds damage and truncation, not tampering.
std::uint64_t checkpoint_checksum(std::string_view bytes);

// The same checksum over bytes that come in pieces (the file is written from its sections as
// they are, without first joining them into one buffer).
class ChecksumStream {
 public:
  void add(std::string_view bytes);
  std::uint64_t value() const;

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ull;
  char carry_[8] = {};
  std::size_t carried_ = 0;
};

// The file's bytes, in pieces that point into `checkpoint` (and into `scratch`, which holds the
// header and the section prefixes): the whole file is their concatenation.
std::vector<std::string_view> checkpoint_pieces(const Checkpoint& checkpoint,
                                                std::vector<std::string>& scratch);
std::string encode_checkpoint(const Checkpoint& checkpoint);
// Checks magic, version, length and checksum, in that order, so the message says the first
// thing that is wrong. Throws CheckpointError naming `file`.
Checkpoint decode_checkpoint(std::string_view bytes, const std::string& file);

// Written under a temporary name, flushed to disk (fsync) and renamed: a checkpoint is complete
// or absent, also after a power cut.
void write_checkpoint(const std::filesystem::path& file, const Checkpoint& checkpoint);
Checkpoint read_checkpoint(const std::filesystem::path& file);

}  // namespace mesosph::scenario
