#!/usr/bin/env node
// node-mavlink as the independent reference peer for Parkbot's interop tests.
//
//   node interop.js encode SEED ID,ID,... [--key HEX] [--v1]
//       prints one JSON line per id: {"id","hex","fields"} for a frame node-mavlink encoded
//       from seeded random field values (signed with KEY when given; sysid 42, compid 7)
//   node interop.js decode [--key HEX]
//       reads such JSON lines on stdin (frames Parkbot encoded, with the values it put in)
//       and prints one line per frame: {"id","crc_ok","signed","signature_ok","mismatches":[...]}
//   node interop.js layout ID,ID,...
//       prints node-mavlink's definition of each message: {"id","name","crc_extra","fields":[...],
//       "standard_id"} (standard_id: node-mavlink's own dialects already use this id)
//   node interop.js sample SEED COUNT ID,ID,... DIR [--key HEX]
//       writes DIR/sample.tlog (8-byte big-endian microsecond timestamp before each frame) and
//       DIR/sample.bin (the same frames as a raw stream, with garbage between them): COUNT
//       frames of random ids from the list (v2, v2 signed with KEY, v1), plus frames of ids
//       Parkbot does not define (VFR_HUD, BATTERY_STATUS) and one corrupted frame; writes
//       DIR/sample.jsonl (one {"id","fields"} line per intact frame, in order) and prints the
//       counts `parkbot mavlink decode` must report: {"frames","by_id","crc_errors",
//       "unknown_ids","signed"}
//
// Field values in JSON: 64-bit integers as decimal strings, char[] as strings, arrays as arrays.
'use strict';
const nm = require('node-mavlink');
const { loadDialect } = require('./parkbot_dialect');
const readline = require('readline');

const dialect = loadDialect();
const REGISTRY = { ...nm.minimal.REGISTRY, ...nm.common.REGISTRY, ...dialect.registry };
const MAGIC = { ...nm.MSG_ID_MAGIC_NUMBER, ...dialect.magic };

function option(name) {
  const i = process.argv.indexOf(name);
  return i >= 0 ? process.argv[i + 1] : undefined;
}

function mulberry32(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6D2B79F5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

function randomValue(rand, type) {
  const int = (lo, hi) => lo + Math.floor(rand() * (hi - lo + 1));
  const big = (bits, signed) => {
    let v = 0n;
    for (let i = 0; i < bits / 16; i++) v = (v << 16n) | BigInt(int(0, 0xffff));
    return signed ? BigInt.asIntN(bits, v) : v;
  };
  switch (type) {
    case 'int8_t': return int(-128, 127);
    case 'uint8_t': case 'uint8_t_mavlink_version': return int(0, 255);
    case 'int16_t': return int(-32768, 32767);
    case 'uint16_t': return int(0, 65535);
    case 'int32_t': return int(-2147483648, 2147483647);
    case 'uint32_t': return int(0, 4294967295);
    case 'int64_t': return big(64, true);
    case 'uint64_t': return big(64, false);
    case 'float': return Math.fround((rand() - 0.5) * 2e6);
    case 'double': return (rand() - 0.5) * 2e12;
    case 'char': return String.fromCharCode(int(32, 126));
    default: throw new Error(`no random value for ${type}`);
  }
}

function toJsonValue(v) {
  if (typeof v === 'bigint') return v.toString();
  if (Array.isArray(v)) return v.map(toJsonValue);
  return v;
}

function fromJsonValue(v, type) {
  if (type.startsWith('int64_t') || type.startsWith('uint64_t'))
    return Array.isArray(v) ? v.map(BigInt) : BigInt(v);
  return v;
}

/// A message of class clazz with seeded random field values, and those values as JSON.
function randomMessage(clazz, rand) {
    const msg = new clazz();
    const fields = {};
    for (const f of clazz.FIELDS) {
      let value;
      if (f.type === 'char[]') {
        const n = Math.floor(rand() * (f.length + 1));
        value = Array.from({ length: n }, () => randomValue(rand, 'char')).join('');
      } else if (f.type.endsWith('[]')) {
        value = Array.from({ length: f.length }, () => randomValue(rand, f.type.slice(0, -2)));
      } else {
        value = randomValue(rand, f.type);
      }
      // A random fraction of extension fields stays zero, to exercise truncation.
      if (f.extension && rand() < 0.3) value = f.type === 'char[]' ? '' : Array.isArray(value) ? value.map(() => 0) : (typeof value === 'bigint' ? 0n : 0);
      msg[f.name] = value;
      fields[f.source] = toJsonValue(value);
    }
    return { msg, fields };
}

function encode() {
  const seed = Number(process.argv[3]);
  const ids = process.argv[4].split(',').map(Number);
  const key = option('--key') ? Buffer.from(option('--key'), 'hex') : null;
  const v1 = process.argv.includes('--v1');
  const rand = mulberry32(seed);
  const protocol = v1 ? new nm.MavLinkProtocolV1(42, 7)
    : new nm.MavLinkProtocolV2(42, 7, key ? nm.MavLinkProtocolV2.IFLAG_SIGNED : 0);
  let seq = 0;
  const now = Date.now();
  for (const id of ids) {
    const clazz = REGISTRY[id];
    if (!clazz) throw new Error(`node-mavlink does not know message ${id}`);
    const { msg, fields } = randomMessage(clazz, rand);
    let buffer = protocol.serialize(msg, seq++ & 255);
    if (key) buffer = protocol.sign(buffer, 3, key, now + seq);
    console.log(JSON.stringify({ id, hex: buffer.toString('hex'), fields }));
  }
}

const STX = [nm.MavLinkProtocolV1.START_BYTE, nm.MavLinkProtocolV2.START_BYTE];

function sample() {
  const fs = require('fs');
  const path = require('path');
  const seed = Number(process.argv[3]);
  const count = Number(process.argv[4]);
  const ids = process.argv[5].split(',').map(Number);
  const dir = process.argv[6];
  const key = option('--key') ? Buffer.from(option('--key'), 'hex') : null;
  const rand = mulberry32(seed);
  const unknown = [74, 147]; // VFR_HUD, BATTERY_STATUS: real ArduPilot traffic Parkbot does not define
  const plain = new nm.MavLinkProtocolV2(1, 1);
  const signer = new nm.MavLinkProtocolV2(1, 1, nm.MavLinkProtocolV2.IFLAG_SIGNED);
  const v1 = new nm.MavLinkProtocolV1(1, 1);
  const expected = { frames: 0, by_id: {}, crc_errors: 0, unknown_ids: 0, signed: 0 };
  const tlog = [];
  const raw = [];
  const lines = [];
  // A fixed start (2025-12-06), so the files depend on the seed alone.
  const start_ms = 1765000000000;
  let time_us = BigInt(start_ms) * 1000n;
  let seq = 0;
  const timestamp = () => {
    // Timestamps without STX bytes, so a damaged record cannot make one look like a frame.
    const b = Buffer.alloc(8);
    do { time_us += 1000n + BigInt(Math.floor(rand() * 100000)); b.writeBigUInt64BE(time_us); }
    while (b.some(x => STX.includes(x)));
    return b;
  };
  const corruptAt = Math.floor(count / 2);
  let prevUnknown = false;
  let corrupted = false; // one corrupted frame, the first suitable one from the middle on
  for (let i = 0; i < count; i++) {
    const isUnknown = rand() < 0.1;
    const id = isUnknown ? unknown[Math.floor(rand() * unknown.length)] : ids[Math.floor(rand() * ids.length)];
    const clazz = REGISTRY[id];
    const { msg, fields } = randomMessage(clazz, rand);
    const kind = rand();
    const protocol = kind < 0.2 && id < 256 ? v1 : kind < 0.5 && key ? signer : plain;
    let frame = protocol.serialize(msg, seq++ & 255);
    if (protocol === signer) frame = protocol.sign(frame, 2, key, start_ms + i);
    if (i >= corruptAt && !corrupted) {
      // A corrupted copy of a known frame before it: a flipped payload byte, and no STX
      // byte after its first one (so it is exactly one CRC error).
      const bad = Buffer.from(frame);
      bad[bad[0] === STX[1] ? 10 : 6] ^= 0x01;
      if (!isUnknown && bad.subarray(1).every(x => !STX.includes(x))) {
        tlog.push(timestamp(), bad);
        raw.push(bad);
        expected.crc_errors++;
        corrupted = true;
      }
    }
    tlog.push(timestamp(), frame);
    // Garbage between frames in the raw stream (no STX bytes: it only costs bytes), never
    // right after a frame of an unknown id: its CRC cannot be checked, so Parkbot takes it
    // for a frame only when the next frame (or the end) follows directly.
    if (!prevUnknown)
      raw.push(Buffer.from(Array.from({ length: Math.floor(rand() * 6) }, () => Math.floor(rand() * 0xfc))));
    raw.push(frame);
    prevUnknown = isUnknown;
    expected.frames++;
    expected.by_id[id] = (expected.by_id[id] || 0) + 1;
    if (isUnknown) expected.unknown_ids++;
    if (protocol === signer) expected.signed++;
    if (!isUnknown) lines.push(JSON.stringify({ id, fields }));
  }
  fs.writeFileSync(path.join(dir, 'sample.tlog'), Buffer.concat(tlog));
  fs.writeFileSync(path.join(dir, 'sample.bin'), Buffer.concat(raw));
  fs.writeFileSync(path.join(dir, 'sample.jsonl'), lines.join('\n') + '\n');
  console.log(JSON.stringify(expected));
}

function same(a, b) {
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x, i) => same(x, b[i]));
  return a === b;
}

function decodeOne(line, key) {
  const { id, hex, fields } = JSON.parse(line);
  const buffer = Buffer.from(hex, 'hex');
  const out = { id, crc_ok: false, signed: false, signature_ok: false, mismatches: [] };
  const stx = buffer[0];
  const protocol = stx === nm.MavLinkProtocolV2.START_BYTE ? new nm.MavLinkProtocolV2() : new nm.MavLinkProtocolV1();
  // The splitter validates framing and CRC exactly as it does on a live stream.
  const splitter = new nm.MavLinkPacketSplitter({}, { magicNumbers: MAGIC });
  const frames = [];
  splitter.on('data', f => frames.push(f));
  splitter.write(buffer);
  out.crc_ok = frames.length === 1 && frames[0].buffer.length === buffer.length;
  const header = protocol.header(buffer);
  if (header.msgid !== id) out.mismatches.push(`msgid ${header.msgid} != ${id}`);
  const clazz = REGISTRY[header.msgid];
  if (!clazz) {
    out.mismatches.push(`unknown id ${header.msgid}`);
    return out;
  }
  const data = protocol.data(protocol.payload(buffer), clazz);
  for (const f of clazz.FIELDS) {
    if (!(f.source in fields)) {
      out.mismatches.push(`${f.source}: missing in Parkbot's values`);
      continue;
    }
    const expected = fromJsonValue(fields[f.source], f.type);
    if (!same(data[f.name], expected))
      out.mismatches.push(`${f.source}: node-mavlink decoded ${JSON.stringify(toJsonValue(data[f.name]))}, Parkbot encoded ${JSON.stringify(fields[f.source])}`);
  }
  const signature = protocol instanceof nm.MavLinkProtocolV2 ? protocol.signature(buffer, header) : null;
  out.signed = !!signature;
  if (signature && key) out.signature_ok = signature.matches(key);
  return out;
}

async function decode() {
  const key = option('--key') ? Buffer.from(option('--key'), 'hex') : null;
  const rl = readline.createInterface({ input: process.stdin });
  for await (const line of rl) {
    if (!line.trim()) continue;
    try {
      console.log(JSON.stringify(decodeOne(line, key)));
    } catch (e) {
      console.log(JSON.stringify({ id: -1, crc_ok: false, mismatches: [`exception: ${e.message}`] }));
    }
  }
}

function layout() {
  for (const id of process.argv[3].split(',').map(Number)) {
    const c = REGISTRY[id];
    if (!c) {
      console.log(JSON.stringify({ id, missing: true }));
      continue;
    }
    console.log(JSON.stringify({ id, name: c.MSG_NAME, crc_extra: MAGIC[id], length: c.PAYLOAD_LENGTH,
      standard_id: id in nm.MSG_ID_MAGIC_NUMBER,
      fields: c.FIELDS.map(f => ({ name: f.source, type: f.type === 'uint8_t_mavlink_version' ? 'uint8_t' : f.type.replace('[]', ''),
        array_length: f.length, offset: f.offset, extension: f.extension })) }));
  }
}

const mode = process.argv[2];
if (mode === 'encode') encode();
else if (mode === 'decode') decode();
else if (mode === 'layout') layout();
else if (mode === 'sample') sample();
else {
  console.error('usage: interop.js encode SEED IDS [--key HEX] [--v1] | decode [--key HEX] | layout IDS'
    + ' | sample SEED COUNT IDS DIR [--key HEX]');
  process.exit(2);
}
