#include "gpipm_bag/compression.hpp"

#include <algorithm>

#include <lz4frame.h>
#include <zstd.h>

#include "gpipm_bag/mcap_error.hpp"

namespace gpipm::bag {

std::string_view compression_name(Compression compression) {
  switch (compression) {
    case Compression::none: return "";
    case Compression::zstd: return "zstd";
    case Compression::lz4: return "lz4";
  }
  return "";
}

Compression compression_from_name(std::string_view name, const std::string& where) {
  if (name.empty()) return Compression::none;
  if (name == "zstd") return Compression::zstd;
  if (name == "lz4") return Compression::lz4;
  throw McapError(where + ": unknown compression '" + std::string(name) + "' (expected \"\", \"zstd\" or \"lz4\")");
}

Compression compression_from_option(std::string_view value) {
  if (value == "none" || value.empty()) return Compression::none;
  if (value == "zstd") return Compression::zstd;
  if (value == "lz4") return Compression::lz4;
  throw McapError("compression option: unknown value '" + std::string(value) + "' (expected none, zstd or lz4)");
}

std::uint64_t frame_content_size(Compression compression, const std::uint8_t* data, std::size_t size) {
  if (compression == Compression::zstd) {
    const unsigned long long content = ZSTD_getFrameContentSize(data, size);
    if (content == ZSTD_CONTENTSIZE_ERROR || content == ZSTD_CONTENTSIZE_UNKNOWN) return kUnknownContentSize;
    return content;
  }
  if (compression == Compression::lz4) {
    LZ4F_dctx* context = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&context, LZ4F_VERSION))) return kUnknownContentSize;
    LZ4F_frameInfo_t info{};
    std::size_t consumed = size;
    const std::size_t result = LZ4F_getFrameInfo(context, &info, data, &consumed);
    LZ4F_freeDecompressionContext(context);
    if (LZ4F_isError(result) || info.contentSize == 0) return kUnknownContentSize;
    return info.contentSize;
  }
  return size;
}

Compressor::Compressor(Compression compression, int level) : compression_(compression), level_(level) {
  if (compression_ == Compression::zstd) {
    zstd_context_ = ZSTD_createCCtx();
    if (zstd_context_ == nullptr) throw McapError("zstd: cannot create a compression context");
  } else if (compression_ == Compression::lz4) {
    LZ4F_cctx* context = nullptr;
    if (LZ4F_isError(LZ4F_createCompressionContext(&context, LZ4F_VERSION))) {
      throw McapError("lz4: cannot create a compression context");
    }
    lz4_context_ = context;
  }
}

Compressor::~Compressor() {
  if (zstd_context_ != nullptr) ZSTD_freeCCtx(static_cast<ZSTD_CCtx*>(zstd_context_));
  if (lz4_context_ != nullptr) LZ4F_freeCompressionContext(static_cast<LZ4F_cctx*>(lz4_context_));
}

void Compressor::compress(const std::uint8_t* data, std::size_t size, std::vector<std::uint8_t>& out) {
  if (compression_ == Compression::zstd) {
    out.resize(ZSTD_compressBound(size));
    // The one-shot API stores the content size in the frame header, which readers can check.
    const std::size_t written =
        ZSTD_compressCCtx(static_cast<ZSTD_CCtx*>(zstd_context_), out.data(), out.size(), data, size, level_);
    if (ZSTD_isError(written)) throw McapError(std::string("zstd compression: ") + ZSTD_getErrorName(written));
    out.resize(written);
  } else if (compression_ == Compression::lz4) {
    LZ4F_preferences_t preferences{};
    preferences.frameInfo.contentSize = size;
    preferences.frameInfo.blockSizeID = LZ4F_max4MB;
    out.resize(LZ4F_compressFrameBound(size, &preferences));
    auto* context = static_cast<LZ4F_cctx*>(lz4_context_);
    std::size_t written = LZ4F_compressBegin(context, out.data(), out.size(), &preferences);
    if (!LZ4F_isError(written)) {
      const std::size_t body =
          LZ4F_compressUpdate(context, out.data() + written, out.size() - written, data, size, nullptr);
      if (LZ4F_isError(body)) {
        written = body;
      } else {
        written += body;
        const std::size_t end = LZ4F_compressEnd(context, out.data() + written, out.size() - written, nullptr);
        written = LZ4F_isError(end) ? end : written + end;
      }
    }
    if (LZ4F_isError(written)) throw McapError(std::string("lz4 compression: ") + LZ4F_getErrorName(written));
    out.resize(written);
  } else {
    throw McapError("Compressor::compress called for uncompressed chunks");
  }
}

Decompressor::Decompressor() = default;

Decompressor::~Decompressor() {
  if (zstd_context_ != nullptr) ZSTD_freeDCtx(static_cast<ZSTD_DCtx*>(zstd_context_));
  if (lz4_context_ != nullptr) LZ4F_freeDecompressionContext(static_cast<LZ4F_dctx*>(lz4_context_));
}

void Decompressor::decompress(Compression compression, const std::uint8_t* data, std::size_t size, std::uint8_t* out,
                              std::size_t out_size, const std::string& where) {
  if (compression == Compression::none) {
    if (size != out_size) {
      throw McapError(where + ": uncompressed chunk holds " + std::to_string(size) + " bytes, expected " +
                      std::to_string(out_size));
    }
    if (size > 0) std::copy(data, data + size, out);
    return;
  }
  if (compression == Compression::zstd) {
    if (zstd_context_ == nullptr) {
      zstd_context_ = ZSTD_createDCtx();
      if (zstd_context_ == nullptr) throw McapError(where + ": cannot create a zstd decompression context");
    }
    const unsigned long long content_size = ZSTD_getFrameContentSize(data, size);
    if (content_size == ZSTD_CONTENTSIZE_ERROR) throw McapError(where + ": not a zstd frame");
    if (content_size != ZSTD_CONTENTSIZE_UNKNOWN && content_size != out_size) {
      throw McapError(where + ": zstd frame holds " + std::to_string(content_size) + " bytes, chunk claims " +
                      std::to_string(out_size));
    }
    const std::size_t produced = ZSTD_decompressDCtx(static_cast<ZSTD_DCtx*>(zstd_context_), out, out_size, data, size);
    if (ZSTD_isError(produced)) {
      throw McapError(where + ": zstd decompression failed: " + ZSTD_getErrorName(produced));
    }
    if (produced != out_size) {
      throw McapError(where + ": zstd data decompressed to " + std::to_string(produced) + " bytes, expected " +
                      std::to_string(out_size));
    }
    return;
  }
  // LZ4 frame: a chunk may hold one or more concatenated frames; decompress until input and output
  // are both consumed.
  if (lz4_context_ == nullptr) {
    LZ4F_dctx* context = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&context, LZ4F_VERSION))) {
      throw McapError(where + ": cannot create an lz4 decompression context");
    }
    lz4_context_ = context;
  }
  auto* context = static_cast<LZ4F_dctx*>(lz4_context_);
  LZ4F_resetDecompressionContext(context);
  std::size_t in_pos = 0;
  std::size_t out_pos = 0;
  while (in_pos < size) {
    std::size_t in_step = size - in_pos;
    std::size_t out_step = out_size - out_pos;
    const std::size_t hint = LZ4F_decompress(context, out + out_pos, &out_step, data + in_pos, &in_step, nullptr);
    if (LZ4F_isError(hint)) throw McapError(where + ": lz4 decompression failed: " + LZ4F_getErrorName(hint));
    in_pos += in_step;
    out_pos += out_step;
    if (in_step == 0 && out_step == 0) {
      throw McapError(where + ": lz4 data decompresses to more than the " + std::to_string(out_size) +
                      " bytes the chunk claims");
    }
  }
  if (out_pos != out_size) {
    throw McapError(where + ": lz4 data decompressed to " + std::to_string(out_pos) + " bytes, expected " +
                    std::to_string(out_size));
  }
}

}  // namespace gpipm::bag
