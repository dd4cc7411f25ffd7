// A gpipm session as Foxglove reads it: @mcap/core's indexed reader opens the file (checking its CRCs), and every
// message of every channel is decoded by Foxglove's ROS 2 reader from the file's own ros2msg schema text, parsed
// by @foxglove/rosmsg. Prints the header's profile and, per topic, its type and how many messages decoded; exits 1
// when a schema is not ros2msg, a message does not decode, or the file holds no message.
//   node read_mcap.mjs FILE
import fs from "node:fs";
import { createRequire } from "node:module";

const require = createRequire(import.meta.url);
const { McapIndexedReader } = require("@mcap/core");
const { parse } = require("@foxglove/rosmsg");
const { MessageReader } = require("@foxglove/rosmsg2-serialization");

const file = process.argv[2];
if (!file) {
  console.error("usage: node read_mcap.mjs FILE");
  process.exit(2);
}
const fd = fs.openSync(file, "r");
const size = fs.fstatSync(fd).size;
const readable = {
  size: async () => BigInt(size),
  read: async (offset, length) => {
    const buf = Buffer.alloc(Number(length));
    fs.readSync(fd, buf, 0, Number(length), Number(offset));
    return new Uint8Array(buf.buffer, buf.byteOffset, buf.length);
  },
};
// gpipm writes zstd chunks by default, rosbag2's presets zstd, and gpipm lz4 on request.
const zstd = require("@foxglove/wasm-zstd");
const lz4 = require("@foxglove/wasm-lz4");
await zstd.isLoaded;
await lz4.isLoaded;
const decompressHandlers = {
  zstd: (data, size) => zstd.decompress(data, Number(size)),
  lz4: (data, size) => lz4(data, Number(size)),
};
const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
console.log(`profile ${reader.header.profile}, library ${reader.header.library}`);
const readers = new Map();
const counts = new Map();
let failures = 0;
for (const [id, channel] of reader.channelsById) {
  const schema = reader.schemasById.get(channel.schemaId);
  if (!schema) {
    console.log(`${channel.topic}: no schema`);
    failures++;
    continue;
  }
  if (schema.encoding !== "ros2msg") {
    console.log(`${channel.topic}: schema ${schema.name} has encoding '${schema.encoding}', not ros2msg`);
    failures++;
    continue;
  }
  try {
    const defs = parse(new TextDecoder().decode(schema.data), { ros2: true });
    readers.set(id, new MessageReader(defs));
    counts.set(id, 0);
  } catch (e) {
    console.log(`${channel.topic}: schema ${schema.name} does not parse: ${e.message}`);
    failures++;
  }
}
let total = 0;
for await (const m of reader.readMessages()) {
  const r = readers.get(m.channelId);
  if (!r) continue;
  try {
    r.readMessage(m.data);
    counts.set(m.channelId, counts.get(m.channelId) + 1);
    total++;
  } catch (e) {
    const c = reader.channelsById.get(m.channelId);
    console.log(`${c.topic}: message at ${m.logTime} does not decode: ${e.message}`);
    failures++;
  }
}
for (const [id, n] of counts) {
  const c = reader.channelsById.get(id);
  console.log(`${c.topic} [${reader.schemasById.get(c.schemaId).name}]: ${n} decoded`);
}
if (total === 0) {
  console.log("no message decoded");
  failures++;
}
process.exit(failures ? 1 : 0);
