// node mcap_read.js FILE.mcap [TOPIC...]: reads an MCAP file back with @mcap/core's indexed reader and
// prints what test_export.py checks, as JSON: the library that wrote it, its statistics, every channel
// with its schema's name and encoding, the messages per channel counted by iterating them, the first
// message of each channel decoded, and every message of the TOPICs named, decoded, with its log time
// (as a decimal string of nanoseconds).
"use strict";
const fs = require("fs");
const { McapIndexedReader } = require("@mcap/core");

async function main() {
  const fd = fs.openSync(process.argv[2], "r");
  const size = BigInt(fs.fstatSync(fd).size);
  const readable = {
    size: async () => size,
    read: async (offset, length) => {
      const buf = Buffer.alloc(Number(length));
      fs.readSync(fd, buf, 0, Number(length), Number(offset));
      return buf;
    },
  };
  const reader = await McapIndexedReader.Initialize({ readable });
  const channels = {};
  for (const [id, ch] of reader.channelsById) {
    const schema = reader.schemasById.get(ch.schemaId);
    channels[id] = { topic: ch.topic, schema: schema.name, schema_encoding: schema.encoding, message_encoding: ch.messageEncoding, count: 0, first: null };
    if (process.argv.slice(3).includes(ch.topic)) channels[id].all = [];
  }
  let total = 0, lastTime = -1n, ordered = true;
  for await (const m of reader.readMessages()) {
    const c = channels[m.channelId];
    if (c.count === 0) c.first = JSON.parse(Buffer.from(m.data).toString("utf8"));
    if (c.all) c.all.push({ log_time_ns: String(m.logTime), message: JSON.parse(Buffer.from(m.data).toString("utf8")) });
    ++c.count;
    ++total;
    if (m.logTime < lastTime) ordered = false;
    lastTime = m.logTime;
  }
  console.log(JSON.stringify({
    library: reader.header.library,
    statistics: { messages: Number(reader.statistics.messageCount), channels: reader.statistics.channelCount, schemas: reader.statistics.schemaCount },
    iterated: total, ordered, channels: Object.values(channels),
  }));
}
main().catch((e) => { console.error(String(e && e.stack || e)); process.exit(1); });
