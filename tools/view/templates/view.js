// unbolt view: draws the embedded scene (tools/view/ViewPage.cpp writes the data) with Debian's three.js.
// window.unbolt is the page's interface for scripts and tests: ready, errors, duration, setTime(t), pixels().
(function () {
  'use strict';
  const api = window.unbolt = { ready: false, errors: [], firstFrameMs: null, marks: { script: performance.now() } };
  window.addEventListener('error', (e) => api.errors.push(String(e.message || e)));
  window.addEventListener('unhandledrejection', (e) => api.errors.push('unhandled rejection: ' + String(e.reason)));
  const data = JSON.parse(document.getElementById('unbolt-data').textContent);
  const $ = (id) => document.getElementById(id);
  const fmt = (v) => (Math.abs(v) >= 1e4 || (Math.abs(v) < 1e-3 && v !== 0)) ? v.toExponential(3) : v.toPrecision(4);
  const COLOURS = { moving: 0x2f6fdf, fixed: 0xb4b8be, tree: 0x8250df, raw: 0x7a7a7a, min: 0xff00ff };

  async function inflate(b64) {
    const bin = atob(b64);
    const bytes = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
    const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('deflate'));
    return new Response(stream).arrayBuffer();
  }
  async function geometryOf(packed) {
    const buf = await inflate(packed.data);
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(buf, 0, packed.vertices * 3), 3));
    g.setIndex(new THREE.BufferAttribute(new Uint32Array(buf, packed.vertices * 12, packed.triangles * 3), 1));
    g.computeVertexNormals();
    return g;
  }

  // Renderer, camera, controls; frames are drawn on demand (a change, a step of playback).
  const host = $('viewport');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.localClippingEnabled = true;
  host.appendChild(renderer.domElement);
  api.marks.context = performance.now();
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xffffff);
  const camera = new THREE.PerspectiveCamera(40, 1, 1e-3, 1e3);
  scene.add(camera);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x606070, 0.75));
  const headlight = new THREE.DirectionalLight(0xffffff, 0.6);
  headlight.position.set(0.3, 0.5, 1);
  camera.add(headlight);
  const controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.screenSpacePanning = true;
  let pending = false;
  function render() { pending = false; renderer.render(scene, camera); }
  function requestRender() { if (!pending) { pending = true; requestAnimationFrame(render); } }
  controls.addEventListener('change', requestRender);
  function resize() {
    const w = Math.max(host.clientWidth, 1), h = Math.max(host.clientHeight, 1);
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    requestRender();
  }
  window.addEventListener('resize', resize);

  const section = new THREE.Plane(new THREE.Vector3(0, 0, -1), 0);
  const partMaterials = [];
  const groups = [];  // one per part: the part's mesh and pieces, posed together

  function partMaterial(colour) {
    const m = new THREE.MeshStandardMaterial({ color: colour, flatShading: true, metalness: 0.05, roughness: 0.75,
                                               side: THREE.DoubleSide });
    partMaterials.push(m);
    return m;
  }
  function pieceColours(count, starts, vertices) {
    const c = new Float32Array(vertices * 3), col = new THREE.Color();
    for (let p = 0; p < count; ++p) {
      col.setHSL((p * 0.618034) % 1, 0.65, 0.55);
      const end = p + 1 < count ? starts[p + 1] : vertices;
      for (let v = starts[p]; v < end; ++v) c.set([col.r, col.g, col.b], 3 * v);
    }
    return new THREE.BufferAttribute(c, 3);
  }

  // Which parts move: the parts of the tracks; the others are fixed.
  const movingParts = new Set(data.tracks.map((t) => t.part));

  async function buildParts() {
    // Every mesh inflates at once (the browser decompresses them in parallel).
    const meshes = await Promise.all(data.parts.map((p) => geometryOf(p.mesh)));
    const pieceMeshes = await Promise.all(data.parts.map((p) => p.pieces ? geometryOf(p.pieces) : null));
    for (let i = 0; i < data.parts.length; ++i) {
      const p = data.parts[i];
      const group = new THREE.Group();
      const mesh = new THREE.Mesh(meshes[i], partMaterial(movingParts.has(i) ? COLOURS.moving : COLOURS.fixed));
      group.add(mesh);
      group.userData = { mesh, pieces: null, moving: movingParts.has(i) };
      if (p.pieces) {
        const g = pieceMeshes[i];
        g.setAttribute('color', pieceColours(p.pieces.piece_vertices.length, p.pieces.piece_vertices, p.pieces.vertices));
        const m = new THREE.MeshStandardMaterial({ vertexColors: THREE.VertexColors, flatShading: true,
                                                   side: THREE.DoubleSide, roughness: 0.8 });
        partMaterials.push(m);
        const pieces = new THREE.Mesh(g, m);
        pieces.visible = false;
        group.add(pieces);
        group.userData.pieces = pieces;
      }
      scene.add(group);
      groups.push(group);
    }
  }

  // Tracks: the timeline is the tracks one after the other.
  function timeline(tracks) {
    let start = 0;
    return tracks.map((t) => {
      const d = t.times.length ? t.times[t.times.length - 1] : 0;
      const e = { track: t, start, duration: d };
      start += d;
      return e;
    });
  }
  const finalLine = timeline(data.tracks);
  const rawLine = timeline(data.raw_tracks || []);
  let active = finalLine;
  const durationOf = (line) => line.length ? line[line.length - 1].start + line[line.length - 1].duration : 0;

  function poseAt(track, tau) {
    const ts = track.times, ps = track.poses, n = ps.length;
    if (n === 0) return { t: [0, 0, 0], q: [0, 0, 0, 1] };
    const mk = (a) => ({ t: a.slice(0, 3), q: a.length === 7 ? a.slice(3) : [0, 0, 0, 1] });
    if (n === 1 || tau <= 0) return mk(ps[0]);
    if (tau >= ts[n - 1]) return mk(ps[n - 1]);
    let lo = 0, hi = n - 1;
    while (hi - lo > 1) { const mid = (lo + hi) >> 1; if (ts[mid] <= tau) lo = mid; else hi = mid; }
    const u = ts[hi] > ts[lo] ? (tau - ts[lo]) / (ts[hi] - ts[lo]) : 1;
    const a = mk(ps[lo]), b = mk(ps[hi]);
    const qa = new THREE.Quaternion(...a.q), qb = new THREE.Quaternion(...b.q);
    THREE.Quaternion.slerp(qa, qb, qa, u);
    return { t: a.t.map((v, k) => v + u * (b.t[k] - v)), q: [qa.x, qa.y, qa.z, qa.w] };
  }
  function applyPose(group, center, pose) {
    // x' = R (x - c) + c + t
    const q = new THREE.Quaternion(...pose.q);
    const c = new THREE.Vector3(...center);
    group.quaternion.copy(q);
    group.position.copy(c).add(new THREE.Vector3(...pose.t)).sub(c.clone().applyQuaternion(q));
  }

  // The path lines: coloured by clearance where it was sampled, the minimum marked.
  const overlays = { raw: new THREE.Group(), tree: new THREE.Group(), path: new THREE.Group() };
  Object.values(overlays).forEach((g) => { g.renderOrder = 10; scene.add(g); });
  overlays.raw.visible = false;
  overlays.tree.visible = false;
  const scale = data.scale;
  let clearanceRange = null;

  function clearanceColour(d, out) {
    const { lo, hi } = clearanceRange;
    const f = d <= lo ? 0 : d >= hi ? 1 : Math.log(d / lo) / Math.log(hi / lo);
    // red -> yellow -> green
    const red = new THREE.Color(0xd62728), yellow = new THREE.Color(0xffd60a), green = new THREE.Color(0x2ca02c);
    return f < 0.5 ? out.copy(red).lerp(yellow, f * 2) : out.copy(yellow).lerp(green, (f - 0.5) * 2);
  }
  function lineOf(points, colours, colour, dashed) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
    let m;
    if (colours) {
      g.setAttribute('color', new THREE.Float32BufferAttribute(colours, 3));
      m = new THREE.LineBasicMaterial({ vertexColors: THREE.VertexColors, depthTest: false, transparent: true });
    } else if (dashed) {
      m = new THREE.LineDashedMaterial({ color: colour, dashSize: 0.01 * scale, gapSize: 0.006 * scale, depthTest: false,
                                      transparent: true });
    } else {
      m = new THREE.LineBasicMaterial({ color: colour, depthTest: false, transparent: true, opacity: 0.8 });
    }
    const line = new THREE.Line(g, m);
    if (dashed) line.computeLineDistances();
    line.renderOrder = 10;
    return line;
  }
  function pointsOf(points, colours, size) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
    g.setAttribute('color', new THREE.Float32BufferAttribute(colours, 3));
    const p = new THREE.Points(g, new THREE.PointsMaterial({ size, sizeAttenuation: false, vertexColors: THREE.VertexColors,
                                                             depthTest: false, transparent: true }));
    p.renderOrder = 11;
    return p;
  }
  function centrePath(track) {
    const c = track.center, out = [];
    track.poses.forEach((p) => out.push(c[0] + p[0], c[1] + p[1], c[2] + p[2]));
    return out;
  }

  function buildPaths() {
    let lo = Infinity, hi = 0;
    data.tracks.forEach((t) => {
      if (!t.clearance) return;
      t.clearance.d.forEach((d) => { if (d > 0) lo = Math.min(lo, d); });
      hi = Math.max(hi, t.clearance.search_radius);
    });
    // Red at the penetration tolerance and below (contact), green from the search radius (0.1 L) on.
    if (hi > 0) clearanceRange = { lo: Math.min(Math.max(lo, data.tolerance || 0, 1e-7 * scale), hi / 10), hi };
    for (const t of data.tracks) {
      if (t.clearance && t.clearance.t.length > 1 && clearanceRange) {
        const pts = [], cols = [], col = new THREE.Color(), c = t.center;
        t.clearance.p.forEach((p, i) => {
          pts.push(c[0] + p[0], c[1] + p[1], c[2] + p[2]);
          clearanceColour(t.clearance.d[i], col);
          cols.push(col.r, col.g, col.b);
        });
        overlays.path.add(lineOf(pts, cols));
        overlays.path.add(pointsOf(pts, cols, 5));
      } else if (t.poses.length > 1) {
        overlays.path.add(lineOf(centrePath(t), null, 0x1f6feb));
      }
    }
    for (const t of data.raw_tracks || []) if (t.poses.length > 1) overlays.raw.add(lineOf(centrePath(t), null, COLOURS.raw, true));
    const min = minimum();
    if (min) {
      const track = data.tracks[0];
      const pose = poseAt(track, min.t);
      // A dot of constant screen size, drawn over everything (overlays go after the translucent parts).
      const col = new THREE.Color(COLOURS.min);
      const dot = pointsOf([track.center[0] + pose.t[0], track.center[1] + pose.t[1], track.center[2] + pose.t[2]],
                           [col.r, col.g, col.b], 14);
      dot.renderOrder = 12;
      overlays.path.add(dot);
    }
  }
  function minimum() {
    if (data.min_clearance) return data.min_clearance;
    const t = data.tracks[0];
    if (!t || !t.clearance || !t.clearance.d.length) return null;
    let k = 0;
    t.clearance.d.forEach((d, i) => { if (d < t.clearance.d[k]) k = i; });
    return { t: t.clearance.t[k], d: t.clearance.d[k], at_least: t.clearance.d[k] >= t.clearance.search_radius };
  }

  function buildTree() {
    const tree = data.tree;
    if (!tree || !tree.vertices || !data.tracks.length) { $('show-tree').disabled = true; return; }
    const c = data.tracks[0].center, v = tree.vertices;
    const pos = [], at = (i) => [c[0] + v[i][0], c[1] + v[i][1], c[2] + v[i][2]];
    tree.edges.forEach(([a, b]) => pos.push(...at(a), ...at(b)));
    if (pos.length) {
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
      const seg = new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: COLOURS.tree, transparent: true, opacity: 0.6,
                                                                          depthTest: false }));
      seg.renderOrder = 9;
      overlays.tree.add(seg);
    }
    const pts = [], cols = [], col = new THREE.Color(COLOURS.tree);
    v.forEach((_, i) => { pts.push(...at(i)); cols.push(col.r, col.g, col.b); });
    if (pts.length) overlays.tree.add(pointsOf(pts, cols, 3));
  }

  // State: the time along the active timeline, the display toggles.
  let time = 0;
  const sliderMax = 10000;
  function setTime(t) {
    const total = durationOf(active);
    time = Math.min(Math.max(t, 0), total);
    $('slider').value = total > 0 ? Math.round(time / total * sliderMax) : 0;
    let current = -1;
    active.forEach((e, k) => {
      const g = groups[e.track.part];
      let tau;
      if (time < e.start) tau = 0;
      else if (time <= e.start + e.duration || k === active.length - 1) { tau = time - e.start; if (current < 0) current = k; }
      else tau = e.duration;
      applyPose(g, e.track.center, poseAt(e.track, tau));
      const gone = time > e.start + e.duration && k < active.length - 1;
      g.userData.gone = gone;
    });
    styleParts();
    describe(current);
    requestRender();
  }
  function describe(current) {
    const total = durationOf(active);
    const e = active[Math.max(current, 0)];
    let text = 't = ' + time.toFixed(3) + ' / ' + total.toFixed(3) + ' s';
    if (e) {
      const p = poseAt(e.track, time - e.start);
      text += '\n' + (e.track.label ? e.track.label + ' ' : '') + 'x y z = ' + p.t.map(fmt).join(' ') + ' ' + data.units;
      if (data.rotation) {
        const q = new THREE.Quaternion(...p.q);
        const angle = 2 * Math.acos(Math.min(1, Math.abs(q.w))) * 180 / Math.PI;
        text += '\nq = ' + p.q.map((v) => v.toFixed(4)).join(' ') + ' (' + angle.toFixed(2) + ' deg)';
      }
      const cl = e.track.clearance;
      if (cl && cl.t.length) {
        let k = 0;
        const tau = time - e.start;
        while (k + 1 < cl.t.length && cl.t[k + 1] <= tau) ++k;
        const d = cl.d[k], far = d >= cl.search_radius;
        let line = 'clearance ' + (far ? '> ' : '') + fmt(d) + ' ' + data.units;
        const min = minimum();
        if (min) line += '\nminimum ' + (min.at_least ? 'at least ' : '') + fmt(min.d) + ' ' + data.units + ' at t = ' + min.t.toFixed(3) + ' s';
        $('clearance').textContent = line;
      }
    }
    $('pose').textContent = text;
    document.querySelectorAll('#steps li').forEach((li, k) => li.classList.toggle('current', k === current));
  }
  function styleParts() {
    const translucent = $('show-translucent').checked, pieces = $('show-pieces').checked;
    groups.forEach((g) => {
      const fade = g.userData.gone || (!g.userData.moving && translucent);
      const opacity = g.userData.gone ? 0.15 : fade ? 0.35 : 1;
      const materials = [g.userData.mesh.material];
      if (g.userData.pieces) materials.push(g.userData.pieces.material);
      materials.forEach((m) => {
        if (m.opacity === opacity) return;
        m.transparent = opacity < 1;
        m.opacity = opacity;
        m.depthWrite = opacity === 1;
        m.needsUpdate = true;
      });
      if (g.userData.pieces) { g.userData.pieces.visible = pieces; g.userData.mesh.visible = !pieces; }
    });
  }
  let box = new THREE.Box3();
  function applySection() {
    const on = $('show-section').checked;
    const axis = 'xyz'.indexOf($('section-axis').value);
    const f = Number($('section-offset').value) / 1000;
    const n = new THREE.Vector3(0, 0, 0);
    n.setComponent(axis, -1);
    section.normal.copy(n);
    section.constant = box.min.getComponent(axis) + f * (box.max.getComponent(axis) - box.min.getComponent(axis));
    partMaterials.forEach((m) => { m.clippingPlanes = on ? [section] : []; m.needsUpdate = true; });
    requestRender();
  }

  function frameCamera() {
    box = new THREE.Box3();
    groups.forEach((g) => box.expandByObject(g));
    const fit = box.clone();
    data.tracks.forEach((t) => {
      if (!t.poses.length) return;
      const p = t.poses[t.poses.length - 1];
      fit.expandByPoint(new THREE.Vector3(t.center[0] + p[0], t.center[1] + p[1], t.center[2] + p[2]));
    });
    const size = fit.getSize(new THREE.Vector3()).length() || 1;
    const centre = fit.getCenter(new THREE.Vector3());
    const dir = new THREE.Vector3(1, 0.7, 1.3).normalize();
    camera.position.copy(centre).addScaledVector(dir, 1.5 * size);
    camera.near = size / 1000;
    camera.far = size * 100;
    camera.updateProjectionMatrix();
    controls.target.copy(centre);
    controls.update();
  }

  function buildPanel() {
    const s = data.summary || {};
    $('summary').innerHTML = '';
    Object.keys(s).forEach((k) => {
      const div = document.createElement('div');
      div.className = 'mono';
      div.textContent = k + ': ' + (typeof s[k] === 'number' && !Number.isInteger(s[k]) ? fmt(s[k]) : String(s[k]));
      $('summary').appendChild(div);
    });
    (data.steps || []).forEach((st, k) => {
      const li = document.createElement('li');
      li.textContent = (st.part || '') + (st.time_s !== undefined ? ' (' + fmt(st.time_s) + ' s)' : '') + (st.note ? ': ' + st.note : '');
      li.addEventListener('click', () => { stop(); setTime(finalLine[k] ? finalLine[k].start : 0); });
      $('steps').appendChild(li);
    });
    if (clearanceRange) {
      $('legend').innerHTML = '<div>clearance (' + data.units + ', log)</div><div class="bar"></div>' +
        '<div class="mono">' + fmt(clearanceRange.lo) + ' ... ' + fmt(clearanceRange.hi) + '+, magenta: minimum</div>';
    }
    (data.notes || []).forEach((n) => {
      const p = document.createElement('div');
      p.className = 'note';
      p.textContent = n;
      $('notes').appendChild(p);
    });
    if (!(data.raw_tracks || []).length) $('show-raw').disabled = true;
    if (!data.parts.some((p) => p.pieces)) $('show-pieces').disabled = true;
  }

  // Playback.
  let playing = false, last = 0;
  function stop() { playing = false; $('play').textContent = 'Play'; }
  function tick(now) {
    if (!playing) return;
    const rate = Number($('rate').value);
    setTime(time + (now - last) / 1000 * rate);
    last = now;
    if (time >= durationOf(active)) { stop(); return; }
    requestAnimationFrame(tick);
  }
  function wire() {
    $('play').addEventListener('click', () => {
      if (playing) { stop(); return; }
      if (time >= durationOf(active)) setTime(0);
      playing = true;
      $('play').textContent = 'Pause';
      last = performance.now();
      requestAnimationFrame(tick);
    });
    $('slider').max = sliderMax;
    $('slider').addEventListener('input', () => { stop(); setTime(Number($('slider').value) / sliderMax * durationOf(active)); });
    $('show-raw').addEventListener('change', () => {
      overlays.raw.visible = $('show-raw').checked;
      active = $('show-raw').checked && rawLine.length ? rawLine : finalLine;
      stop();
      setTime(0);
    });
    $('show-tree').addEventListener('change', () => { overlays.tree.visible = $('show-tree').checked; requestRender(); });
    $('show-pieces').addEventListener('change', () => { styleParts(); requestRender(); });
    $('show-translucent').addEventListener('change', () => { styleParts(); requestRender(); });
    ['show-section', 'section-axis', 'section-offset'].forEach((id) => $(id).addEventListener('input', applySection));
    $('show-section').addEventListener('change', applySection);
  }

  // For scripts and tests: counts of the rendered pixels by colour class, and the moving part's centroid.
  api.pixels = function () {
    render();
    const src = renderer.domElement, w = src.width, h = src.height;
    const c = document.createElement('canvas');
    c.width = w; c.height = h;
    const ctx = c.getContext('2d');
    ctx.drawImage(src, 0, 0);
    const px = ctx.getImageData(0, 0, w, h).data;
    const out = { width: w, height: h, part: { count: 0, cx: 0, cy: 0 }, red: 0, yellow: 0, green: 0, magenta: 0 };
    for (let i = 0, k = 0; i < px.length; i += 4, ++k) {
      const r = px[i], g = px[i + 1], b = px[i + 2];
      if (b > r + 50 && b > g + 20) { ++out.part.count; out.part.cx += k % w; out.part.cy += Math.floor(k / w); }
      else if (r > 170 && g < 90 && b < 90) ++out.red;
      else if (r > 180 && g > 160 && b < 90) ++out.yellow;
      else if (g > r + 40 && g > b + 40) ++out.green;
      else if (r > 200 && b > 200 && g < 80) ++out.magenta;
    }
    if (out.part.count) { out.part.cx /= out.part.count; out.part.cy /= out.part.count; }
    return out;
  };
  api.setTime = (t) => { stop(); setTime(t); render(); };
  // Mean time of n frames drawn to completion (turning the camera a little each time), ms.
  api.frameMs = function (n) {
    const gl = renderer.getContext(), t0 = performance.now();
    for (let i = 0; i < n; ++i) {
      const offset = camera.position.clone().sub(controls.target).applyAxisAngle(camera.up, 0.02);
      camera.position.copy(controls.target).add(offset);
      controls.update();
      render();
      gl.finish();
    }
    return (performance.now() - t0) / n;
  };
  api.render = render;

  async function start() {
    const t0 = performance.now();
    await buildParts();
    api.marks.parts = performance.now();
    buildPaths();
    api.marks.paths = performance.now();
    buildTree();
    buildPanel();
    wire();
    api.marks.panel = performance.now();
    resize();
    frameCamera();
    setTime(0);
    applySection();
    api.marks.built = performance.now();
    render();
    api.duration = durationOf(finalLine);
    api.rawDuration = durationOf(rawLine);
    api.buildMs = performance.now() - t0;
    api.firstFrameMs = performance.now();
    api.ready = true;
    document.body.dataset.ready = '1';
  }
  start().catch((e) => {
    api.errors.push(String(e && e.stack || e));
    const p = document.createElement('p');
    p.className = 'note';
    p.textContent = 'cannot draw the scene: ' + e;
    $('notes').appendChild(p);
  });
})();
