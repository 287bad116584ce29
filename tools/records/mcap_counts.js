#!/usr/bin/env node
// Reads an MCAP file with @mcap/core (the reference reader Foxglove uses) as an independent
// check of `parkbot trials export --format mcap`:
//   node mcap_counts.js FILE.mcap
// prints {"profile","library","schemas","channels":{"/pose":{"encoding","schema"},...},
//         "messages":{"/pose":n,...},"statistics":{"/pose":n,...},"bad_json":n,"footer":bool}
'use strict';
const fs = require('fs');
const { McapStreamReader } = require('@mcap/core');

const reader = new McapStreamReader({ validateCrcs: true });
reader.append(new Uint8Array(fs.readFileSync(process.argv[2])));
const out = { profile: null, library: null, schemas: 0, channels: {}, messages: {}, statistics: {}, bad_json: 0,
              footer: false, out_of_order: 0 };
const topics = {};
const schemas = {};
const lastTime = {};
let rec;
while ((rec = reader.nextRecord()) !== undefined) {
  switch (rec.type) {
    case 'Header': out.profile = rec.profile; out.library = rec.library; break;
    case 'Schema': if (!schemas[rec.id]) { schemas[rec.id] = rec.name; out.schemas++; } break;
    case 'Channel':
      topics[rec.id] = rec.topic;
      out.channels[rec.topic] = { encoding: rec.messageEncoding, schema: schemas[rec.schemaId] || null };
      break;
    case 'Message': {
      const topic = topics[rec.channelId];
      out.messages[topic] = (out.messages[topic] || 0) + 1;
      try { JSON.parse(Buffer.from(rec.data).toString('utf8')); } catch (e) { out.bad_json++; }
      if (lastTime[topic] !== undefined && rec.logTime < lastTime[topic]) out.out_of_order++;
      lastTime[topic] = rec.logTime;
      break;
    }
    case 'Statistics':
      for (const [id, n] of rec.channelMessageCounts) out.statistics[topics[id]] = Number(n);
      break;
    case 'Footer': out.footer = true; break;
    default: break;
  }
}
if (!reader.done()) { console.error('mcap: the reader did not reach the end of the file'); process.exit(1); }
console.log(JSON.stringify(out));
