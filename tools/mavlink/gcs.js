#!/usr/bin/env node
// A minimal ground station made of node-mavlink (the reference peer) on a real UDP socket.
//
//   node gcs.js [--port P] [--count N] [--seconds S] [--key HEX]
//
// Listens on 127.0.0.1:P (0: any free port; the first line printed is {"listening":PORT}),
// prints one JSON line per MAVLink frame received: {"msgid","name","sysid","compid","seq",
// "signed","signature_ok","fields"} (fields decoded by node-mavlink; 64-bit integers as
// decimal strings), answers the first sender with a GCS HEARTBEAT (sysid 255, compid 190,
// signed with KEY when given) after each frame, and exits after N frames (0 on success) or
// after S seconds (exit 3: fewer frames than asked for).
'use strict';
const dgram = require('dgram');
const nm = require('node-mavlink');
const { loadDialect } = require('./parkbot_dialect');

const dialect = loadDialect();
const REGISTRY = { ...nm.minimal.REGISTRY, ...nm.common.REGISTRY, ...dialect.registry };
const MAGIC = { ...nm.MSG_ID_MAGIC_NUMBER, ...dialect.magic };

function option(name, fallback) {
  const i = process.argv.indexOf(name);
  return i >= 0 ? process.argv[i + 1] : fallback;
}
const port = Number(option('--port', '0'));
const count = Number(option('--count', '10'));
const seconds = Number(option('--seconds', '10'));
const key = option('--key') ? Buffer.from(option('--key'), 'hex') : null;

function jsonValue(v) {
  if (typeof v === 'bigint') return v.toString();
  if (Array.isArray(v)) return v.map(jsonValue);
  return v;
}

const socket = dgram.createSocket('udp4');
const splitter = new nm.MavLinkPacketSplitter({}, { magicNumbers: MAGIC });
const reader = splitter.pipe(new nm.MavLinkPacketParser());
const gcs = new nm.MavLinkProtocolV2(255, 190, key ? nm.MavLinkProtocolV2.IFLAG_SIGNED : 0);
let peer = null;
let received = 0;
let seq = 0;
let lastSigned = 0; // ms; MAVLink signing needs strictly increasing timestamps per stream

function answer() {
  const hb = new nm.minimal.Heartbeat();
  hb.type = nm.minimal.MavType.GCS;
  hb.autopilot = nm.minimal.MavAutopilot.INVALID;
  hb.mavlinkVersion = 3;
  let buffer = gcs.serialize(hb, seq++ & 255);
  // Several answers can fall in one millisecond (Date.now()'s resolution): step the
  // timestamp on, as the signing spec asks, or the receiver rightly rejects them as replays.
  if (key) {
    lastSigned = Math.max(Date.now(), lastSigned + 1);
    buffer = gcs.sign(buffer, 7, key, lastSigned);
  }
  socket.send(buffer, peer.port, peer.address);
}

reader.on('data', packet => {
  const clazz = REGISTRY[packet.header.msgid];
  const out = { msgid: packet.header.msgid, name: clazz ? clazz.MSG_NAME : null, sysid: packet.header.sysid,
    compid: packet.header.compid, seq: packet.header.seq, signed: !!packet.signature,
    signature_ok: !!(packet.signature && key && packet.signature.matches(key)), fields: null };
  if (clazz) {
    const data = packet.protocol.data(packet.payload, clazz);
    out.fields = {};
    for (const f of clazz.FIELDS) out.fields[f.source] = jsonValue(data[f.name]);
  }
  console.log(JSON.stringify(out));
  if (peer) answer();
  if (++received >= count) {
    socket.close();
    process.exit(0);
  }
});

socket.on('message', (msg, rinfo) => {
  if (!peer) peer = { address: rinfo.address, port: rinfo.port };
  splitter.write(msg);
});
socket.bind(port, '127.0.0.1', () => console.log(JSON.stringify({ listening: socket.address().port })));
setTimeout(() => {
  console.error(`gcs.js: ${received} of ${count} frames in ${seconds} s`);
  process.exit(3);
}, seconds * 1000);
