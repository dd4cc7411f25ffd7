// Reads MCAP files with @mcap/core (the reference reader of the MCAP project), CRCs validated, and prints one JSON
// line per file: message count, bytes and a checksum of every payload per topic, schemas, metadata, and the record
// kinds the streaming reader saw. Exits 1 with the reader's error when a file is rejected.
//   node read_with_mcap_core.cjs FILE...
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const fs = require("node:fs");
const zstd = require("@foxglove/wasm-zstd");
const lz4 = require("@foxglove/wasm-lz4");

// FNV-1a over the payload bytes, so that the test can compare them with what it wrote.
function fnv1a(bytes, hash) {
  for (let i = 0; i < bytes.length; i++) hash = Math.imul(hash ^ bytes[i], 16777619) >>> 0;
  return hash;
}

async function read(path, decompressHandlers) {
  const data = fs.readFileSync(path);
  const readable = {
    size: async () => BigInt(data.length),
    read: async (offset, length) => data.subarray(Number(offset), Number(offset + length)),
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  const topics = {};
  for await (const m of reader.readMessages({ validateCrcs: true })) {
    const topic = reader.channelsById.get(m.channelId).topic;
    const t = (topics[topic] = topics[topic] || { messages: 0, bytes: 0, fnv: 2166136261 });
    t.messages++;
    t.bytes += m.data.length;
    t.fnv = fnv1a(m.data, t.fnv);
  }
  const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  stream.append(data);
  const records = {};
  for (let r; (r = stream.nextRecord()); ) records[r.type] = (records[r.type] || 0) + 1;
  if (!stream.done()) throw new Error(`${path}: the stream reader did not reach the end`);
  return {
    path,
    statistics_messages: Number(reader.statistics ? reader.statistics.messageCount : -1),
    schemas: [...reader.schemasById.values()].map((s) => `${s.name}|${s.encoding}`),
    channels: [...reader.channelsById.values()].map((c) => `${c.topic}|${c.messageEncoding}`),
    metadata: reader.metadataIndexes.map((m) => m.name),
    topics,
    records,
  };
}

async function main() {
  await zstd.isLoaded;
  await lz4.isLoaded;
  const decompressHandlers = {
    zstd: (buffer, size) => zstd.decompress(buffer, Number(size)),
    lz4: (buffer, size) => lz4(buffer, Number(size)),
  };
  for (const path of process.argv.slice(2)) console.log(JSON.stringify(await read(path, decompressHandlers)));
}

main().catch((error) => {
  console.error(`@mcap/core rejected the file: ${error.message}`);
  process.exit(1);
});
