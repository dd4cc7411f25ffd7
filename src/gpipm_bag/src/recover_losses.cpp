#include "recover_losses.hpp"

#include <exception>

#include "gpipm_bag/mcap_error.hpp"
#include "little_endian.hpp"

namespace gpipm::bag::detail {
namespace {

// The Message Index record of one channel of a chunk; throws McapError when it is not there.
MessageIndex read_message_index(const ReadOnlyFile& input, const ChunkIndex& chunk, std::uint64_t offset) {
  const std::uint64_t indexes_start = chunk.chunk_start_offset + chunk.chunk_length;
  std::uint8_t prefix[kRecordPrefixSize];
  input.read_at(offset, prefix, sizeof prefix, "message index");
  const std::uint64_t length = load_u64(prefix + 1);
  if (prefix[0] != static_cast<std::uint8_t>(Opcode::message_index) || offset < indexes_start ||
      length > chunk.message_index_length) {
    throw McapError(input.path() + ": offset " + std::to_string(offset) + ": no Message Index record there");
  }
  ByteBuffer content(length);
  input.read_at(offset + kRecordPrefixSize, content.data(), content.size(), "message index");
  return parse_message_index(RecordView{prefix[0], content.data(), length, offset, false, 0});
}

// Message counts of a lost chunk: per topic from its Message Index records when they read, else the
// total from their size (a prefix, a channel id and an array length per channel, 16 bytes a message).
void count_messages(const ReadOnlyFile& input, const ChunkIndex& chunk, const std::map<std::uint16_t, Channel>& channels,
                    LostChunk& lost) {
  try {
    for (const auto& [channel_id, offset] : chunk.message_index_offsets) {
      const std::uint64_t n = read_message_index(input, chunk, offset).records.size();
      const auto channel = channels.find(channel_id);
      const std::string topic = channel == channels.end() ? "channel " + std::to_string(channel_id) : channel->second.topic;
      lost.messages_by_topic[topic] += n;
      lost.messages += n;
    }
    lost.messages_known = true;
    return;
  } catch (const std::exception&) {
    lost.messages = 0;
    lost.messages_by_topic.clear();
  }
  const std::uint64_t overhead = chunk.message_index_offsets.size() * (kRecordPrefixSize + 2 + 4);
  if (chunk.message_index_length >= overhead && (chunk.message_index_length - overhead) % 16 == 0) {
    lost.messages = (chunk.message_index_length - overhead) / 16;
    lost.messages_known = true;
  }
}

}  // namespace

void account_losses(const McapReader& summary, const ReadOnlyFile& input, const std::set<std::uint64_t>& kept_chunks,
                    const std::map<std::uint16_t, std::uint64_t>& kept_by_channel, RecoverReport& report) {
  for (const ChunkIndex& chunk : summary.chunk_indexes()) {
    if (kept_chunks.count(chunk.chunk_start_offset) != 0) continue;
    LostChunk lost;
    lost.offset = chunk.chunk_start_offset;
    lost.length = chunk.chunk_length;
    lost.message_start_time = chunk.message_start_time;
    lost.message_end_time = chunk.message_end_time;
    count_messages(input, chunk, summary.channels(), lost);
    report.lost_chunks.push_back(std::move(lost));
  }
  if (!summary.has_statistics()) return;
  const Statistics& statistics = summary.statistics();
  report.lost_messages = statistics.message_count > report.messages ? statistics.message_count - report.messages : 0;
  for (const auto& [channel_id, count] : statistics.channel_message_counts) {
    const auto kept = kept_by_channel.find(channel_id);
    const std::uint64_t kept_count = kept == kept_by_channel.end() ? 0 : kept->second;
    const auto channel = summary.channels().find(channel_id);
    if (count > kept_count && channel != summary.channels().end()) {
      report.lost_messages_by_topic[channel->second.topic] += count - kept_count;
    }
  }
}

}  // namespace gpipm::bag::detail
