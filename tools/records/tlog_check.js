#!/usr/bin/env node
// Reads a tlog (8-byte big-endian microsecond timestamp before each frame) with node-mavlink,
// ArduPilot's MAVLink implementation, as an independent check of `parkbot trials export
// --format tlog`: each record's frame goes through node-mavlink's MavLinkPacketSplitter, which
// validates framing and the CRC (with the Parkbot dialect's CRC_EXTRA).
//   node tlog_check.js FILE.tlog
// prints {"records","valid","crc_errors","unknown","by_id":{...},"first_us","last_us","monotonic"}
'use strict';
const fs = require('fs');
const nm = require('node-mavlink');
const { loadDialect } = require('../mavlink/parkbot_dialect');

const dialect = loadDialect();
const MAGIC = { ...nm.MSG_ID_MAGIC_NUMBER, ...dialect.magic };
const data = fs.readFileSync(process.argv[2]);
const out = { records: 0, valid: 0, crc_errors: 0, unknown: 0, by_id: {}, first_us: null, last_us: null, monotonic: true,
              truncated: false };
let pos = 0;
let previous = -1n;
while (pos + 8 < data.length) {
  const t = data.readBigUInt64BE(pos);
  const stx = data[pos + 8];
  let length;
  if (stx === 0xfd) length = 10 + data[pos + 9] + 2 + ((data[pos + 10] & 1) ? 13 : 0);
  else if (stx === 0xfe) length = 6 + data[pos + 9] + 2;
  else { out.truncated = true; break; }
  if (pos + 8 + length > data.length) { out.truncated = true; break; }
  const frame = data.subarray(pos + 8, pos + 8 + length);
  const splitter = new nm.MavLinkPacketSplitter({}, { magicNumbers: MAGIC, onCrcError: () => { out.crc_errors++; } });
  let got = 0;
  splitter.on('data', () => { got++; });
  splitter.write(frame);
  out.records++;
  if (got === 1) {
    out.valid++;
    const id = stx === 0xfd ? frame[7] | (frame[8] << 8) | (frame[9] << 16) : frame[5];
    out.by_id[id] = (out.by_id[id] || 0) + 1;
  }
  out.unknown += splitter.unknownPackages || 0;
  if (t < previous) out.monotonic = false;
  previous = t;
  if (out.first_us === null) out.first_us = t.toString();
  out.last_us = t.toString();
  pos += 8 + length;
}
console.log(JSON.stringify(out));
