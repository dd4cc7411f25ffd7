#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace gpipm::bag {

// Chunk compression modes MCAP names "" (none), "zstd" and "lz4" (LZ4 frame format).
enum class Compression { none, zstd, lz4 };

// The name stored in chunk records: "", "zstd" or "lz4".
std::string_view compression_name(Compression compression);
// Inverse of compression_name; throws McapError naming `where` for an unknown name.
Compression compression_from_name(std::string_view name, const std::string& where);
// Parses a user-facing option value: "none", "zstd" or "lz4".
Compression compression_from_option(std::string_view value);

inline constexpr std::uint64_t kUnknownContentSize = ~std::uint64_t{0};
// The uncompressed size a zstd or lz4 frame header announces, or kUnknownContentSize when the
// header does not say (or cannot be parsed; decompression then reports the error).
std::uint64_t frame_content_size(Compression compression, const std::uint8_t* data, std::size_t size);

// Compresses chunk payloads, keeping its compression context between calls (allocating one per
// chunk would cost more than compressing a small chunk).
class Compressor {
 public:
  // level: zstd level (1 is fast and still shrinks point clouds); ignored for lz4 and none.
  explicit Compressor(Compression compression, int level = 1);
  ~Compressor();
  Compressor(const Compressor&) = delete;
  Compressor& operator=(const Compressor&) = delete;

  Compression compression() const { return compression_; }
  // Replaces `out` with the compressed form of [data, data + size). Not valid for Compression::none.
  void compress(const std::uint8_t* data, std::size_t size, std::vector<std::uint8_t>& out);

 private:
  Compression compression_;
  int level_;
  void* zstd_context_ = nullptr;
  void* lz4_context_ = nullptr;
};

// Decompresses chunk payloads into a buffer of exactly the size the chunk announces.
class Decompressor {
 public:
  Decompressor();
  ~Decompressor();
  Decompressor(const Decompressor&) = delete;
  Decompressor& operator=(const Decompressor&) = delete;

  // Fills [out, out + out_size) from the compressed bytes; throws McapError naming `where` when
  // the data is corrupt or does not decompress to exactly out_size bytes.
  void decompress(Compression compression, const std::uint8_t* data, std::size_t size, std::uint8_t* out,
                  std::size_t out_size, const std::string& where);

 private:
  void* zstd_context_ = nullptr;
  void* lz4_context_ = nullptr;
};

}  // namespace gpipm::bag
