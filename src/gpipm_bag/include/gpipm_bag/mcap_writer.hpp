#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gpipm_bag/compression.hpp"
#include "gpipm_bag/crc32.hpp"
#include "gpipm_bag/mcap_records.hpp"

struct iovec;

namespace gpipm::bag {

namespace detail {
class WriteOnlyFile;
}

struct McapWriterOptions {
  Compression compression = Compression::zstd;
  int zstd_level = 1;
  // A chunk is closed, compressed and written once its uncompressed records reach this size, or before a message
  // that would take them past chunk_size + chunk_size / 8 (a larger message then has a chunk of its own).
  std::size_t chunk_size = 4 * 1024 * 1024;
  std::string profile;
  std::string library = "gpipm_bag";
};

// Writes an MCAP file: messages go into chunks (each followed by its message indexes and written
// to the OS at once, so a killed writer loses at most the open chunk); close() adds the data end
// record and a summary (schemas, channels, statistics, chunk/metadata/attachment indexes, summary
// offsets) with CRCs. Not thread-safe: one writer per thread.
class McapWriter {
 public:
  McapWriter(const std::string& path, McapWriterOptions options = {});
  // Closes the file if close() was not called; errors are reported on stderr, never thrown.
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Returns the new schema's id (1, 2, ...).
  std::uint16_t add_schema(const std::string& name, const std::string& encoding, const std::vector<std::uint8_t>& data);
  std::uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  // Returns the new channel's id (0, 1, ...). schema_id 0 means "no schema"; another id must have
  // been returned by add_schema.
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                            const KeyValueMap& metadata = {});
  // Registers records with the ids they already carry (used to rewrite an existing file).
  void add_schema(const Schema& schema);
  void add_channel(const Channel& channel);

  void write_message(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
                     std::uint64_t publish_time, const std::uint8_t* data, std::size_t size);
  void write_message(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
                     std::uint64_t publish_time, const std::vector<std::uint8_t>& data) {
    write_message(channel_id, sequence, log_time, publish_time, data.data(), data.size());
  }
  void add_metadata(const std::string& name, const KeyValueMap& metadata);
  void add_attachment(const std::string& name, const std::string& media_type, std::uint64_t log_time,
                      std::uint64_t create_time, const std::vector<std::uint8_t>& data);

  // Writes the open chunk now (normally it is written when it reaches chunk_size).
  void flush_chunk();
  // Finishes the file; further calls do nothing. Throws McapError on I/O errors.
  void close();
  bool is_open() const { return file_ != nullptr; }

  const std::string& path() const { return path_; }
  std::uint64_t message_count() const { return statistics_.message_count; }
  // Bytes written to the file so far (the open chunk is not counted).
  std::uint64_t bytes_written() const;

 private:
  void require_open(const char* operation) const;
  // Writes data-section bytes, keeping the data section CRC; buffers [known_first, known_first +
  // known_count) together have CRC `known_crc` already.
  void write_data(const iovec* buffers, int count, const char* what, int known_first = -1, int known_count = 0,
                  std::uint32_t known_crc = 0);
  void count_message(const MessageHeader& message);
  void write_message_as_chunk(const MessageHeader& message, const std::uint8_t* data, std::size_t size);
  // Writes the open chunk's prefix, its stored records (1 to 2 pieces) and its message indexes, in one call.
  void write_chunk(const iovec* stored, int pieces, std::size_t uncompressed_size, bool stored_uncompressed);
  [[noreturn]] void fail(const char* operation, const std::string& detail) const;
  // The open chunk's buffer, reserved once: room past chunk_size for the message that reaches it.
  std::size_t chunk_buffer_size() const { return options_.chunk_size + options_.chunk_size / 8; }

  std::string path_;
  McapWriterOptions options_;
  std::unique_ptr<detail::WriteOnlyFile> file_;
  Crc32 data_crc_;

  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  std::uint16_t next_schema_id_ = 1;
  std::uint32_t next_channel_id_ = 0;

  // The open chunk: uncompressed records, their CRC and per-channel message offsets.
  ByteBuffer chunk_records_;
  Crc32 chunk_crc_;
  std::uint64_t chunk_start_time_ = 0;
  std::uint64_t chunk_end_time_ = 0;
  std::size_t chunk_message_count_ = 0;
  std::map<std::uint16_t, MessageIndex> chunk_indexes_by_channel_;
  std::unique_ptr<Compressor> compressor_;
  ByteBuffer compressed_;
  ByteBuffer scratch_;
  ByteBuffer single_message_;

  Statistics statistics_;
  std::vector<ChunkIndex> chunk_indexes_;
  std::vector<MetadataIndex> metadata_indexes_;
  std::vector<AttachmentIndex> attachment_indexes_;
};

}  // namespace gpipm::bag
