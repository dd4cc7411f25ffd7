#include "gpipm_bag/mcap_writer.hpp"

#include <sys/uio.h>

#include <algorithm>
#include <iostream>

#include "gpipm_bag/mcap_error.hpp"
#include "posix_file.hpp"

namespace gpipm::bag {
namespace {

iovec buffer_of(const ByteBuffer& bytes) { return iovec{const_cast<std::uint8_t*>(bytes.data()), bytes.size()}; }

iovec buffer_of(const std::uint8_t* data, std::size_t size) { return iovec{const_cast<std::uint8_t*>(data), size}; }

}  // namespace

McapWriter::McapWriter(const std::string& path, McapWriterOptions options)
    : path_(path), options_(std::move(options)) {
  if (options_.chunk_size == 0) fail("open", "chunk_size must be positive");
  file_ = std::make_unique<detail::WriteOnlyFile>(path_);
  if (options_.compression != Compression::none) {
    compressor_ = std::make_unique<Compressor>(options_.compression, options_.zstd_level);
  }
  chunk_records_.reserve(chunk_buffer_size());
  ByteBuffer start;
  append_magic(start);
  append_record(start, Header{options_.profile, options_.library});
  const iovec buffer = buffer_of(start);
  write_data(&buffer, 1, "magic and header");
}

McapWriter::~McapWriter() {
  if (!file_) return;
  try {
    close();
  } catch (const std::exception& error) {
    std::cerr << "gpipm_bag: closing " << path_ << " failed: " << error.what() << '\n';
  }
}

void McapWriter::fail(const char* operation, const std::string& detail) const {
  throw McapError(path_ + ": " + operation + ": " + detail);
}

void McapWriter::require_open(const char* operation) const {
  if (!file_) fail(operation, "the writer is closed");
}

void McapWriter::write_data(const iovec* buffers, int count, const char* what, int known_first, int known_count,
                            std::uint32_t known_crc) {
  std::size_t known_size = 0;
  for (int i = 0; i < count; ++i) {
    if (i >= known_first && i < known_first + known_count) known_size += buffers[i].iov_len;
    else data_crc_.update(buffers[i].iov_base, buffers[i].iov_len);
    if (i == known_first + known_count - 1) data_crc_.append(known_crc, known_size);
  }
  file_->write_all(buffers, count, what);
}

std::uint64_t McapWriter::bytes_written() const { return file_ ? file_->position() : 0; }

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding,
                                     const std::vector<std::uint8_t>& data) {
  require_open("add_schema");
  if (next_schema_id_ == 0) fail("add_schema", "more than 65535 schemas");
  Schema schema{next_schema_id_, name, encoding, data};
  add_schema(schema);
  return schema.id;
}

std::uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  return add_schema(name, encoding, std::vector<std::uint8_t>(data.begin(), data.end()));
}

void McapWriter::add_schema(const Schema& schema) {
  require_open("add_schema");
  if (schema.id == 0) fail("add_schema", "schema id 0 is reserved for \"no schema\" ('" + schema.name + "')");
  const auto existing = schemas_.find(schema.id);
  if (existing != schemas_.end()) {
    if (existing->second == schema) return;
    fail("add_schema", "schema id " + std::to_string(schema.id) + " already holds '" + existing->second.name +
                           "', cannot also hold '" + schema.name + "'");
  }
  scratch_.clear();
  append_record(scratch_, schema);
  const iovec buffer = buffer_of(scratch_);
  write_data(&buffer, 1, "schema record");
  schemas_.emplace(schema.id, schema);
  next_schema_id_ = std::max<std::uint16_t>(next_schema_id_, static_cast<std::uint16_t>(schema.id + 1));
  if (schema.id == 0xFFFF) next_schema_id_ = 0;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, const std::string& topic,
                                      const std::string& message_encoding, const KeyValueMap& metadata) {
  require_open("add_channel");
  if (next_channel_id_ > 0xFFFF) fail("add_channel", "more than 65536 channels (topic '" + topic + "')");
  Channel channel{static_cast<std::uint16_t>(next_channel_id_), schema_id, topic, message_encoding, metadata};
  add_channel(channel);
  return channel.id;
}

void McapWriter::add_channel(const Channel& channel) {
  require_open("add_channel");
  if (channel.schema_id != 0 && schemas_.count(channel.schema_id) == 0) {
    fail("add_channel", "channel '" + channel.topic + "' refers to unknown schema id " +
                            std::to_string(channel.schema_id));
  }
  const auto existing = channels_.find(channel.id);
  if (existing != channels_.end()) {
    if (existing->second == channel) return;
    fail("add_channel", "channel id " + std::to_string(channel.id) + " already holds topic '" +
                            existing->second.topic + "', cannot also hold '" + channel.topic + "'");
  }
  scratch_.clear();
  append_record(scratch_, channel);
  const iovec buffer = buffer_of(scratch_);
  write_data(&buffer, 1, "channel record");
  channels_.emplace(channel.id, channel);
  statistics_.channel_message_counts.emplace(channel.id, 0);
  next_channel_id_ = std::max<std::uint32_t>(next_channel_id_, std::uint32_t{channel.id} + 1);
}

void McapWriter::write_message(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
                               std::uint64_t publish_time, const std::uint8_t* data, std::size_t size) {
  require_open("write_message");
  if (channels_.count(channel_id) == 0) {
    fail("write_message", "unknown channel id " + std::to_string(channel_id));
  }
  // A message that would take the chunk past the buffer reserved for it closes the chunk first. The buffer then
  // never grows; growing, it doubled to 9 MB, and the soak saw that as a step in the recorder's memory.
  const std::size_t record_size = kRecordPrefixSize + kMessageFixedSize + size;
  if (chunk_message_count_ > 0 && chunk_records_.size() + record_size > chunk_buffer_size()) flush_chunk();
  if (chunk_message_count_ == 0) {
    chunk_start_time_ = log_time;
    chunk_end_time_ = log_time;
  } else {
    chunk_start_time_ = std::min(chunk_start_time_, log_time);
    chunk_end_time_ = std::max(chunk_end_time_, log_time);
  }
  const MessageHeader message{channel_id, sequence, log_time, publish_time};
  if (!compressor_ && size >= options_.chunk_size) {
    write_message_as_chunk(message, data, size);
    return;
  }
  const std::size_t offset = chunk_records_.size();
  append_message(chunk_records_, message, data, size);
  chunk_crc_.update(chunk_records_.data() + offset, chunk_records_.size() - offset);
  MessageIndex& index = chunk_indexes_by_channel_[channel_id];
  index.channel_id = channel_id;
  index.records.emplace_back(log_time, offset);
  ++chunk_message_count_;
  count_message(message);
  if (chunk_records_.size() >= options_.chunk_size) flush_chunk();
}

void McapWriter::count_message(const MessageHeader& message) {
  const std::uint64_t log_time = message.log_time;
  if (statistics_.message_count == 0) {
    statistics_.message_start_time = log_time;
    statistics_.message_end_time = log_time;
  } else {
    statistics_.message_start_time = std::min(statistics_.message_start_time, log_time);
    statistics_.message_end_time = std::max(statistics_.message_end_time, log_time);
  }
  ++statistics_.message_count;
  ++statistics_.channel_message_counts[message.channel_id];
}

// Uncompressed, a message as large as a chunk becomes a chunk of its own, written straight from the
// caller's buffer: its bytes are read once (for the CRC) and copied once (by the kernel).
void McapWriter::write_message_as_chunk(const MessageHeader& message, const std::uint8_t* data, std::size_t size) {
  flush_chunk();
  single_message_.clear();
  append_message_header(single_message_, message, size);
  chunk_crc_.reset();
  chunk_crc_.update(single_message_.data(), single_message_.size());
  chunk_crc_.update(data, size);
  chunk_start_time_ = chunk_end_time_ = message.log_time;
  chunk_message_count_ = 1;
  MessageIndex& index = chunk_indexes_by_channel_[message.channel_id];
  index.channel_id = message.channel_id;
  index.records.emplace_back(message.log_time, 0);
  count_message(message);
  const iovec records[2] = {buffer_of(single_message_.data(), single_message_.size()), buffer_of(data, size)};
  write_chunk(records, 2, single_message_.size() + size, true);
}

void McapWriter::flush_chunk() {
  require_open("flush_chunk");
  if (chunk_records_.empty()) return;
  if (compressor_) {
    try {
      compressor_->compress(chunk_records_.data(), chunk_records_.size(), compressed_);
    } catch (const McapError& error) {
      fail("flush_chunk", error.what());
    }
    const iovec stored = buffer_of(compressed_.data(), compressed_.size());
    write_chunk(&stored, 1, chunk_records_.size(), false);
  } else {
    const iovec stored = buffer_of(chunk_records_.data(), chunk_records_.size());
    write_chunk(&stored, 1, chunk_records_.size(), true);
  }
  chunk_records_.clear();
}

void McapWriter::write_chunk(const iovec* stored, int pieces, std::size_t uncompressed_size, bool stored_uncompressed) {
  std::size_t stored_size = 0;
  for (int i = 0; i < pieces; ++i) stored_size += stored[i].iov_len;
  ChunkHeader header;
  header.message_start_time = chunk_start_time_;
  header.message_end_time = chunk_end_time_;
  header.uncompressed_size = uncompressed_size;
  header.uncompressed_crc = chunk_crc_.value();
  header.compression = std::string(compression_name(options_.compression));
  header.records_size = stored_size;
  scratch_.clear();
  append_chunk_prefix(scratch_, header);
  const std::size_t prefix_size = scratch_.size();

  ChunkIndex chunk_index;
  chunk_index.message_start_time = chunk_start_time_;
  chunk_index.message_end_time = chunk_end_time_;
  chunk_index.chunk_start_offset = file_->position();
  chunk_index.chunk_length = prefix_size + stored_size;
  chunk_index.compression = header.compression;
  chunk_index.compressed_size = stored_size;
  chunk_index.uncompressed_size = header.uncompressed_size;

  // The message indexes follow the chunk; they go out in the same system call.
  std::uint64_t index_offset = chunk_index.chunk_start_offset + chunk_index.chunk_length;
  for (const auto& [channel_id, index] : chunk_indexes_by_channel_) {
    const std::size_t before = scratch_.size();
    append_record(scratch_, index);
    chunk_index.message_index_offsets[channel_id] = index_offset;
    index_offset += scratch_.size() - before;
  }
  chunk_index.message_index_length = scratch_.size() - prefix_size;

  iovec buffers[4];
  buffers[0] = buffer_of(scratch_.data(), prefix_size);
  for (int i = 0; i < pieces; ++i) buffers[1 + i] = stored[i];
  buffers[1 + pieces] = buffer_of(scratch_.data() + prefix_size, scratch_.size() - prefix_size);
  // Uncompressed, the stored records are the bytes chunk_crc_ already covers: no second pass over them.
  if (stored_uncompressed) write_data(buffers, pieces + 2, "chunk", 1, pieces, header.uncompressed_crc);
  else write_data(buffers, pieces + 2, "chunk");

  chunk_indexes_.push_back(std::move(chunk_index));
  ++statistics_.chunk_count;
  chunk_crc_.reset();
  chunk_message_count_ = 0;
  chunk_indexes_by_channel_.clear();
}

void McapWriter::add_metadata(const std::string& name, const KeyValueMap& metadata) {
  require_open("add_metadata");
  scratch_.clear();
  append_record(scratch_, Metadata{name, metadata});
  metadata_indexes_.push_back(MetadataIndex{file_->position(), scratch_.size(), name});
  const iovec buffer = buffer_of(scratch_);
  write_data(&buffer, 1, "metadata record");
  ++statistics_.metadata_count;
}

void McapWriter::add_attachment(const std::string& name, const std::string& media_type, std::uint64_t log_time,
                                std::uint64_t create_time, const std::vector<std::uint8_t>& data) {
  require_open("add_attachment");
  scratch_.clear();
  Attachment attachment;
  attachment.log_time = log_time;
  attachment.create_time = create_time;
  attachment.name = name;
  attachment.media_type = media_type;
  attachment.data = data;
  append_record(scratch_, attachment);
  attachment_indexes_.push_back(
      AttachmentIndex{file_->position(), scratch_.size(), log_time, create_time, data.size(), name, media_type});
  const iovec buffer = buffer_of(scratch_);
  write_data(&buffer, 1, "attachment record");
  ++statistics_.attachment_count;
}

void McapWriter::close() {
  if (!file_) return;
  try {
    flush_chunk();
    ByteBuffer tail;
    append_record(tail, DataEnd{data_crc_.value()});
    const std::uint64_t summary_start = file_->position() + tail.size();

    // Summary records grouped by opcode, each group located by a Summary Offset record.
    ByteBuffer summary;
    std::vector<SummaryOffset> groups;
    const auto add_group = [&](Opcode opcode, const auto& records) {
      if (records.empty()) return;
      const std::size_t before = summary.size();
      for (const auto& record : records) append_record(summary, record);
      groups.push_back(SummaryOffset{static_cast<std::uint8_t>(opcode), summary_start + before, summary.size() - before});
    };
    std::vector<Schema> schemas;
    for (const auto& entry : schemas_) schemas.push_back(entry.second);
    std::vector<Channel> channels;
    for (const auto& entry : channels_) channels.push_back(entry.second);
    statistics_.schema_count = static_cast<std::uint16_t>(schemas_.size());
    statistics_.channel_count = static_cast<std::uint32_t>(channels_.size());
    add_group(Opcode::schema, schemas);
    add_group(Opcode::channel, channels);
    add_group(Opcode::statistics, std::vector<Statistics>{statistics_});
    add_group(Opcode::chunk_index, chunk_indexes_);
    add_group(Opcode::attachment_index, attachment_indexes_);
    add_group(Opcode::metadata_index, metadata_indexes_);
    const std::uint64_t summary_offset_start = summary_start + summary.size();
    for (const SummaryOffset& group : groups) append_record(summary, group);

    // The summary CRC covers the summary, the summary offsets and the footer up to its CRC field.
    ByteBuffer footer;
    append_record(footer, Footer{summary_start, summary_offset_start, 0});
    Crc32 summary_crc;
    summary_crc.update(summary.data(), summary.size());
    summary_crc.update(footer.data(), footer.size() - 4);
    const std::uint32_t crc = summary_crc.value();
    for (std::size_t i = 0; i < 4; ++i) footer[footer.size() - 4 + i] = static_cast<std::uint8_t>(crc >> (8 * i));
    append_magic(footer);

    const iovec buffers[3] = {buffer_of(tail), buffer_of(summary), buffer_of(footer)};
    file_->write_all(buffers, 3, "data end, summary and footer");
    file_->close();
    file_.reset();
  } catch (...) {
    file_.reset();
    throw;
  }
}

}  // namespace gpipm::bag
