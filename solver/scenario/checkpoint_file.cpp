#include "solver/scenario/checkpoint_file.hpp"

#include <cstring>
#include <fstream>

#include "solver/scenario/atomic_write.hpp"
#include "solver/scenario/binary_stream.hpp"
#include "solver/scenario/checkpoint_error.hpp"

namespace mesosph::scenario {
namespace {

constexpr std::string_view kMagic = "MESOCKPT";
constexpr std::string_view kEnd = "CKPT-END";
constexpr std::uint64_t kOffset = 0xcbf29ce484222325ull;
constexpr std::uint64_t kPrime = 0x100000001b3ull;
constexpr std::size_t kTrailer = sizeof(std::uint64_t) + kEnd.size();

}  // namespace

const std::string& Checkpoint::section(const std::string& name) const {
  const auto it = sections.find(name);
  if (it == sections.end())
    throw CheckpointError(
        file, "has no section '" + name + "' (written by a build that saved other state)");
  return it->second;
}

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = kOffset;
  for (const char c : bytes) h = (h ^ static_cast<unsigned char>(c)) * kPrime;
  return h;
}

void ChecksumStream::add(std::string_view bytes) {
  // Complete a word begun by the previous piece.
  while (carried_ > 0 && carried_ < 8 && !bytes.empty()) {
    carry_[carried_++] = bytes.front();
    bytes.remove_prefix(1);
  }
  if (carried_ == 8) {
    std::uint64_t word;
    std::memcpy(&word, carry_, 8);
    hash_ = (hash_ ^ word) * kPrime;
    carried_ = 0;
  }
  std::size_t i = 0;
  for (; i + 8 <= bytes.size(); i += 8) {
    std::uint64_t word;
    std::memcpy(&word, bytes.data() + i, 8);
    hash_ = (hash_ ^ word) * kPrime;
  }
  for (; i < bytes.size(); ++i) carry_[carried_++] = bytes[i];
}

std::uint64_t ChecksumStream::value() const {
  std::uint64_t h = hash_;
  for (std::size_t i = 0; i < carried_; ++i)
    h = (h ^ static_cast<unsigned char>(carry_[i])) * kPrime;
  return h;
}

std::uint64_t checkpoint_checksum(std::string_view bytes) {
  ChecksumStream s;
  s.add(bytes);
  return s.value();
}

std::vector<std::string_view> checkpoint_pieces(const Checkpoint& checkpoint,
                                                std::vector<std::string>& scratch) {
  const CheckpointHeader& h = checkpoint.header;
  BinaryWriter w;
  w.u32(h.version);
  w.u32(static_cast<std::uint32_t>(h.dimension));
  w.text(h.case_name);
  w.u64(h.case_hash);
  w.u64(h.step);
  w.f64(h.time);
  w.u32(static_cast<std::uint32_t>(h.threads));
  w.u32(static_cast<std::uint32_t>(checkpoint.sections.size()));
  scratch.clear();
  scratch.reserve(checkpoint.sections.size() + 2);  // the views below must stay valid
  scratch.push_back(std::string(kMagic) + w.bytes());
  std::vector<std::string_view> pieces{scratch.back()};
  ChecksumStream checksum;
  checksum.add(scratch.back());
  for (const auto& [name, bytes] : checkpoint.sections) {
    BinaryWriter prefix;
    prefix.text(name);
    prefix.u64(bytes.size());
    scratch.push_back(prefix.take());
    for (std::string_view piece : {std::string_view(scratch.back()), std::string_view(bytes)}) {
      pieces.push_back(piece);
      checksum.add(piece);
    }
  }
  BinaryWriter trailer;
  trailer.u64(checksum.value());
  scratch.push_back(trailer.take() + std::string(kEnd));
  pieces.push_back(scratch.back());
  return pieces;
}

std::string encode_checkpoint(const Checkpoint& checkpoint) {
  std::vector<std::string> scratch;
  std::string out;
  for (std::string_view piece : checkpoint_pieces(checkpoint, scratch)) out += piece;
  return out;
}

Checkpoint decode_checkpoint(std::string_view bytes, const std::string& file) {
  if (bytes.size() < kMagic.size() || bytes.substr(0, kMagic.size()) != kMagic)
    throw CheckpointError(file, "not a mesosph checkpoint (wrong magic number)");
  Checkpoint c;
  c.file = file;
  CheckpointHeader& h = c.header;
  h.version = BinaryReader(bytes.substr(kMagic.size()), file, "header").u32();
  if (h.version < oldest_readable_checkpoint_version || h.version > checkpoint_format_version)
    throw CheckpointError(file, "checkpoint format version " + std::to_string(h.version) +
                                    ", this mesosph reads versions " +
                                    std::to_string(oldest_readable_checkpoint_version) + " to " +
                                    std::to_string(checkpoint_format_version) +
                                    " only: resume it with the mesosph that wrote it");
  if (bytes.size() < kMagic.size() + kTrailer || bytes.substr(bytes.size() - kEnd.size()) != kEnd)
    throw CheckpointError(file, "truncated (the end marker is missing): the file is incomplete");
  const std::string_view body = bytes.substr(0, bytes.size() - kTrailer);
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + body.size(), sizeof stored);
  if (stored != checkpoint_checksum(body))
    throw CheckpointError(file, "damaged (its checksum does not match its content)");

  BinaryReader r(body.substr(kMagic.size()), file, "header");
  r.u32();  // the version, checked above
  h.dimension = static_cast<int>(r.u32());
  if (h.dimension != 2 && h.dimension != 3) r.fail("dimension " + std::to_string(h.dimension));
  h.case_name = r.text();
  h.case_hash = r.u64();
  h.step = r.u64();
  h.time = r.f64();
  h.threads = static_cast<int>(r.u32());
  const std::uint32_t sections = r.u32();
  for (std::uint32_t k = 0; k < sections; ++k) {
    std::string name = r.text();
    c.sections[name] = r.text();
  }
  r.finish();
  return c;
}

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& checkpoint) {
  std::vector<std::string> scratch;
  write_file_durably(file, checkpoint_pieces(checkpoint, scratch));
}

Checkpoint read_checkpoint(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::error_code error;
  const auto size = std::filesystem::file_size(file, error);
  if (!in || error) throw CheckpointError(file.string(), "cannot be opened (does it exist?)");
  std::string bytes(size, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size)
    throw CheckpointError(file.string(), "cannot be read to its end");
  return decode_checkpoint(bytes, file.string());
}

}  // namespace mesosph::scenario
