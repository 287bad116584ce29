#!/usr/bin/env node
// node-mavlink as the independent peer of Parkbot's RTCM relay (GPS_RTCM_DATA, id 233).
//
//   node rtcm_relay.js decode < FRAMES.bin
//       reads a byte stream of MAVLink frames Parkbot encoded; node-mavlink's splitter checks
//       framing and CRC, its parser decodes GPS_RTCM_DATA; the fragments are joined here by the
//       rule ArduPilot's AP_GPS::handle_gps_rtcm_fragment follows (flags bit 0 fragmented,
//       bits 1-2 fragment id, bits 3-7 sequence; a fragment shorter than 180 bytes, or the
//       fourth, ends a message). Prints one JSON line per message {"hex"} and a last line
//       {"frames","bad_frames","packets"}.
//   node rtcm_relay.js encode < MESSAGES.hex
//       one RTCM message per line (hex); fragments each the same way (sequence 0,1,2...) and
//       prints node-mavlink's GPS_RTCM_DATA frames as hex, one per line.
'use strict';
const nm = require('node-mavlink');
const readline = require('readline');

const REGISTRY = { ...nm.minimal.REGISTRY, ...nm.common.REGISTRY };
const GpsRtcmData = nm.common.GpsRtcmData;

async function decode() {
  const chunks = [];
  for await (const c of process.stdin) chunks.push(c);
  const input = Buffer.concat(chunks);
  const splitter = new nm.MavLinkPacketSplitter({}, { magicNumbers: nm.MSG_ID_MAGIC_NUMBER });
  const parser = new nm.MavLinkPacketParser();
  const packets = [];
  splitter.pipe(parser);
  parser.on('data', p => packets.push(p));
  await new Promise(resolve => { splitter.end(input); parser.on('end', resolve); });
  let parts = [], seq = -1, count = 0;
  const flush = () => {
    if (parts.length) console.log(JSON.stringify({ hex: Buffer.concat(parts).toString('hex') }));
    parts = [];
  };
  for (const p of packets) {
    if (p.header.msgid !== GpsRtcmData.MSG_ID) continue;
    count++;
    const m = p.protocol.data(p.payload, GpsRtcmData);
    const data = Buffer.from(m.data.slice(0, m.len));
    if (!(m.flags & 1)) {
      flush();
      console.log(JSON.stringify({ hex: data.toString('hex') }));
      continue;
    }
    const id = (m.flags >> 1) & 3, s = (m.flags >> 3) & 31;
    if (s !== seq || id !== parts.length) {
      parts = [];
      if (id !== 0) { seq = -1; continue; } // a lost fragment: the message is dropped
      seq = s;
    }
    parts.push(data);
    if (data.length < 180 || id === 3) { flush(); seq = -1; }
  }
  console.log(JSON.stringify({ frames: packets.length, bad_frames: splitter.invalidPackages || 0, packets: count }));
}

async function encode() {
  const protocol = new nm.MavLinkProtocolV2(255, 190);
  const rl = readline.createInterface({ input: process.stdin });
  let seq = 0, frameSeq = 0;
  for await (const line of rl) {
    if (!line.trim()) continue;
    const msg = Buffer.from(line.trim(), 'hex');
    const pieces = [];
    for (let i = 0; i < msg.length; i += 180) pieces.push(msg.subarray(i, i + 180));
    if (msg.length > 180 && msg.length % 180 === 0 && pieces.length < 4) pieces.push(Buffer.alloc(0));
    const fragmented = msg.length > 180;
    pieces.forEach((piece, id) => {
      const m = new GpsRtcmData();
      m.flags = fragmented ? (1 | (id << 1) | ((seq & 31) << 3)) : ((seq & 31) << 3);
      m.len = piece.length;
      m.data = Array.from({ length: 180 }, (_, i) => (i < piece.length ? piece[i] : 0));
      console.log(protocol.serialize(m, frameSeq++ & 255).toString('hex'));
    });
    seq++;
  }
}

const mode = process.argv[2];
if (mode === 'decode') decode();
else if (mode === 'encode') encode();
else {
  console.error('usage: rtcm_relay.js decode < FRAMES.bin | encode < MESSAGES.hex');
  process.exit(2);
}
