// The Parkbot dialect for node-mavlink, built from comms/mavlink/parkbot.xml the way the
// MAVLink generator lays messages out (non-extension fields stable-sorted by element size,
// largest first), with CRC_EXTRA from node-mavlink's own generator (calculateCrcExtra).
// This is independent of Parkbot's C++ definitions, which the interop tests compare to it.
'use strict';
const fs = require('fs');
const path = require('path');
const xml2js = require('xml2js');
const { MavLinkData, MavLinkPacketField, calculateCrcExtra } = require('node-mavlink');

const SIZES = { char: 1, int8_t: 1, uint8_t: 1, int16_t: 2, uint16_t: 2, int32_t: 4, uint32_t: 4,
  int64_t: 8, uint64_t: 8, float: 4, double: 8 };

function loadDialect(xmlPath = path.join(__dirname, '..', '..', 'comms', 'mavlink', 'parkbot.xml')) {
  let doc = null;
  xml2js.parseString(fs.readFileSync(xmlPath, 'utf8'), { async: false }, (err, result) => {
    if (err) throw err;
    doc = result;
  });
  const registry = {};
  const magic = {};
  const xmlText = fs.readFileSync(xmlPath, 'utf8');
  for (const m of doc.mavlink.messages[0].message) {
    const id = Number(m.$.id);
    const name = m.$.name;
    // Extensions: the fields after an <extensions/> marker. xml2js does not keep the order of
    // different elements, so the marker's place is read from the message's own text.
    const block = new RegExp(`<message id="${id}"[^]*?</message>`).exec(xmlText)[0];
    const afterMarker = block.includes('<extensions/>') ? block.split('<extensions/>')[1] : '';
    const extensionNames = new Set([...afterMarker.matchAll(/<field [^>]*name="([a-z0-9_]+)"/g)].map(x => x[1]));
    const fields = (m.field || []).map((f, index) => {
      const match = /^([a-z0-9_]+)(?:\[(\d+)\])?$/.exec(f.$.type);
      const itemType = match[1];
      const arrayLength = match[2] ? Number(match[2]) : 0;
      return { index, name: f.$.name, itemType, arrayLength, extension: extensionNames.has(f.$.name),
        fieldSize: SIZES[itemType], source: { name: f.$.name, type: f.$.type } };
    });
    // Base fields sorted by element size (stable), then the extensions in XML order.
    const ordered = [...fields.filter(f => !f.extension)]
      .sort((a, b) => (b.fieldSize - a.fieldSize) || (a.index - b.index))
      .concat(fields.filter(f => f.extension));
    let offset = 0;
    const packetFields = ordered.map(f => {
      const pf = new MavLinkPacketField(f.name, f.name, offset, f.extension, f.fieldSize,
        f.arrayLength ? `${f.itemType}[]` : f.itemType, '', f.arrayLength);
      offset += f.fieldSize * (f.arrayLength || 1);
      return pf;
    });
    const clazz = class extends MavLinkData {};
    clazz.MSG_ID = id;
    clazz.MSG_NAME = name;
    clazz.PAYLOAD_LENGTH = offset;
    clazz.MAGIC_NUMBER = calculateCrcExtra(name, fields);
    clazz.FIELDS = packetFields;
    registry[id] = clazz;
    magic[id] = clazz.MAGIC_NUMBER;
  }
  return { registry, magic };
}

module.exports = { loadDialect };

if (require.main === module) {
  const { registry } = loadDialect();
  for (const [id, c] of Object.entries(registry))
    console.log(id, c.MSG_NAME, 'crc_extra', c.MAGIC_NUMBER, 'length', c.PAYLOAD_LENGTH,
      c.FIELDS.map(f => `${f.source}@${f.offset}`).join(' '));
}
