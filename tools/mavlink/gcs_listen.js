#!/usr/bin/env node
// node-mavlink (ArduPilot's implementation) acting as a ground station on UDP, to show a
// third-party GCS can read Parkbot's heartbeat and telemetry.
//
//   node gcs_listen.js PORT SECONDS [--need ID,ID,...]
//     listens on 127.0.0.1:PORT (0: any free port) and prints {"port":N} as the first line;
//     answers whoever talks to it with its own GCS heartbeat (1 Hz, sysid 255, compid 190);
//     ends after SECONDS, or once it has seen 2 heartbeats and every id of --need, printing
//     one JSON line: {"frames","bad_frames","by_id":{"0":n,...},"sysids":[...],
//     "last":{"0":{fields},...}} (last: the latest decoded fields per message id;
//     64-bit integers as decimal strings).
'use strict';
const dgram = require('dgram');
const nm = require('node-mavlink');
const { loadDialect } = require('./parkbot_dialect');

const dialect = loadDialect();
const REGISTRY = { ...nm.minimal.REGISTRY, ...nm.common.REGISTRY, ...dialect.registry };
const MAGIC = { ...nm.MSG_ID_MAGIC_NUMBER, ...dialect.magic };

const port = Number(process.argv[2] || 0);
const seconds = Number(process.argv[3] || 10);
const needIdx = process.argv.indexOf('--need');
const need = needIdx > 0 ? process.argv[needIdx + 1].split(',').map(Number) : [];

const summary = { frames: 0, bad_frames: 0, by_id: {}, sysids: [], last: {} };
const json = v => (typeof v === 'bigint' ? v.toString() : Array.isArray(v) ? v.map(json) : v);

const socket = dgram.createSocket('udp4');
const gcs = new nm.MavLinkProtocolV2(255, 190);
let peer = null;
let seq = 0;

function heartbeat() {
  if (!peer) return;
  const hb = new nm.minimal.Heartbeat();
  hb.type = nm.minimal.MavType.GCS;
  hb.autopilot = nm.minimal.MavAutopilot.INVALID;
  hb.baseMode = 0;
  hb.customMode = 0;
  hb.systemStatus = nm.minimal.MavState.ACTIVE;
  hb.mavlinkVersion = 3;
  socket.send(gcs.serialize(hb, seq++ & 255), peer.port, peer.address);
}

function finish() {
  console.log(JSON.stringify(summary));
  socket.close();
  process.exit(0);
}

function done() {
  return (summary.by_id[0] || 0) >= 2 && need.every(id => (summary.by_id[id] || 0) > 0);
}

socket.on('message', (buffer, rinfo) => {
  const first = !peer;
  peer = rinfo;
  if (first) heartbeat();
  // The splitter checks framing and CRC (with the dialect's CRC_EXTRA) as on a live stream.
  const splitter = new nm.MavLinkPacketSplitter({}, { magicNumbers: MAGIC });
  const parser = new nm.MavLinkPacketParser();
  splitter.pipe(parser);
  let good = 0;
  parser.on('data', packet => {
    good++;
    const id = packet.header.msgid;
    summary.frames++;
    summary.by_id[id] = (summary.by_id[id] || 0) + 1;
    if (!summary.sysids.includes(packet.header.sysid)) summary.sysids.push(packet.header.sysid);
    const clazz = REGISTRY[id];
    if (clazz) {
      const data = packet.protocol.data(packet.payload, clazz);
      const fields = {};
      for (const f of clazz.FIELDS) fields[f.source] = json(data[f.name]);
      summary.last[id] = fields;
    }
  });
  splitter.on('end', () => {});
  splitter.write(buffer);
  splitter.end();
  setImmediate(() => {
    if (good === 0) summary.bad_frames++;
    if (done()) finish();
  });
});

socket.bind(port, '127.0.0.1', () => {
  console.log(JSON.stringify({ port: socket.address().port }));
  setInterval(heartbeat, 1000);
  setTimeout(finish, seconds * 1000);
});
