// Loads a formflight CZML into CesiumJS (the npm package `cesium`, run by node) and compares the
// positions Cesium interpolates at a dozen run sample times with the run's own, read from the
// run's GCRF OEM (exact states at those times). Usage:
//   node czml_cesium.cjs CESIUM_DIR FILE.czml FILE.oem BOUND_KM
// Exit 0 when every satellite's position is within BOUND_KM at every checked time.
const path = require('path');
const fs = require('fs');
const [cesiumDir, czmlPath, oemPath, boundText] = process.argv.slice(2);
// Node has no DOM: Cesium's CZML property parser compares types against the browser's Image
// class, so a stand-in class is enough (no image is loaded).
globalThis.Image = class Image {};
const Cesium = require(path.join(path.resolve(cesiumDir), 'node_modules', 'cesium'));
const boundKm = Number(boundText);

// Seconds from the first sample for each sample of each OEM segment: TT is uniform, so the
// difference of two TT calendar dates is plain calendar arithmetic.
function seconds(iso) {
  const m = /^(\d{4})-(\d{2})-(\d{2})T(\d{2}):(\d{2}):(\d{2})(\.\d+)?$/.exec(iso);
  return Date.UTC(+m[1], +m[2] - 1, +m[3], +m[4], +m[5], +m[6]) / 1000 + Number(m[7] || 0);
}
const segments = {};
let name = null;
let inData = false;
for (const line of fs.readFileSync(oemPath, 'ascii').split('\n')) {
  const t = line.trim();
  if (t.startsWith('OBJECT_NAME')) name = t.split('=')[1].trim();
  else if (t === 'META_STOP') { inData = true; segments[name] = []; }
  else if (t === 'META_START') inData = false;
  else if (inData && t && !t.startsWith('COMMENT')) {
    const f = t.split(/\s+/);
    segments[name].push({ s: seconds(f[0]), r: f.slice(1, 4).map(Number) });
  }
}

Cesium.CzmlDataSource.load(JSON.parse(fs.readFileSync(czmlPath, 'utf8'))).then((source) => {
  const doc = source.clock;
  let worst = 0;
  let failures = 0;
  for (const [object, samples] of Object.entries(segments)) {
    const entity = source.entities.getById(object);
    if (!entity || !entity.position || !entity.path || !entity.label) {
      console.log(`${object}: missing in the CZML (position, path or label)`);
      failures++;
      continue;
    }
    const t0 = samples[0].s;
    for (let k = 0; k < 12; k++) {
      const i = Math.min(samples.length - 1, Math.floor(((k + 0.37) * samples.length) / 12));
      const time = Cesium.JulianDate.addSeconds(doc.startTime, samples[i].s - t0, new Cesium.JulianDate());
      const p = entity.position.getValueInReferenceFrame(time, Cesium.ReferenceFrame.INERTIAL);
      const d = Math.hypot(p.x / 1000 - samples[i].r[0], p.y / 1000 - samples[i].r[1], p.z / 1000 - samples[i].r[2]);
      worst = Math.max(worst, d);
      if (!(d <= boundKm)) {
        console.log(`${object} sample ${i}: Cesium's position is ${d} km from the run's (bound ${boundKm} km)`);
        failures++;
      }
    }
  }
  const lines = source.entities.values.filter((e) => e.polyline).length;
  if (lines !== Object.keys(segments).length - 1) {
    console.log(`expected ${Object.keys(segments).length - 1} inter-satellite lines, found ${lines}`);
    failures++;
  }
  console.log(`czml_cesium: ${Object.keys(segments).length} satellites, worst ${worst.toExponential(3)} km, bound ${boundKm} km`);
  process.exit(failures ? 1 : 0);
}).catch((e) => { console.log('Cesium could not load the CZML:', e); process.exit(1); });
