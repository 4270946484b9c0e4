#include "report/grasp_viewer.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "render/gltf.h"
#include "report/grasp_gltf.h"
#include "report/html_escape.h"
#include "experiment/fidelity.h"

namespace graspsim {
namespace {

// Debian's libjs-three (found by CMake): the library and the two example scripts the viewer uses,
// as non-module scripts (examples/js/) that extend the global THREE, so they run from file://.
// Debian's libjs-chart.js (Chart.js 3, its UMD build that sets the global Chart): the charts.
const char* const kLibraryFiles[][2] = {
    {"three.min.js", GRASPSIM_THREE_JS_DIR "/three.min.js"},
    {"GLTFLoader.js", GRASPSIM_THREE_JS_DIR "/examples/js/loaders/GLTFLoader.js"},
    {"OrbitControls.js", GRASPSIM_THREE_JS_DIR "/examples/js/controls/OrbitControls.js"},
    {"chart.min.js", GRASPSIM_CHART_JS_DIR "/chart.min.js"},
};

// The page's script: loads the object and the grasps (the top grasps, then the misses) from
// grasps.js, or on the page over several objects each object's grasps.js as the object selector
// names it; shows one grasp at a time (its static posture, or its recorded dynamic runs on the play
// bar), and reports its first frame (or the first error) in #viewer-status. With the URL's fragment
// #play-test[=dropped|=overlay] it also plays a run and writes what it saw into data-run-*; with
// #toggle-test it shows the convex decomposition and the candidate set instead of the object's mesh
// and writes what it saw into data-toggle-*.
const char kViewerJs[] = R"JS(// graspsim's 3D view of the top grasps and the misses (report.html): three.js r111, no network.
(function () {
  'use strict';
  var status = document.getElementById('viewer-status');
  var fail = window.GRASPSIM_FAIL;  // the page's error hook (PageErrorHookHtml), set before any script
  function failed() { return status.getAttribute('data-state') === 'error'; }
  var objectSelect = document.getElementById('viewer-object');  // the page over several objects
  if (!fail || !window.THREE || !THREE.GLTFLoader || !THREE.OrbitControls || (!objectSelect && !window.GRASPSIM_VIEWER)) {
    status.textContent = 'error: the viewer\'s scripts (viewer/*.js) did not load';
    status.setAttribute('data-state', 'error');
    return;
  }
  var canvas = document.getElementById('viewer-canvas');
  var renderer;
  try {
    renderer = new THREE.WebGLRenderer({canvas: canvas, antialias: true, preserveDrawingBuffer: true});
  } catch (e) {  // three.js has logged the error too: this state replaces it
    status.textContent = 'WebGL is not available: the pictures below show the same grasps.';
    status.setAttribute('data-state', 'no-webgl');
    return;
  }
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.gammaOutput = true;  // the files' colours are linear
  renderer.gammaFactor = 2.2;
  renderer.setClearColor(0xffffff);
  var scene = new THREE.Scene();
  var camera = new THREE.PerspectiveCamera(35, 1, 0.001, 100);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x777777, 0.65));
  var key = new THREE.DirectionalLight(0xffffff, 0.6);
  key.position.set(1, 2, 3);
  camera.add(key);  // lit the same way from any side, as the pictures
  scene.add(camera);
  var controls = new THREE.OrbitControls(camera, canvas);
  var data = null, prefix = '';  // the object shown: its grasps.js, and its folder from this page
  var objectRoot = null, grasps = [], current = -1;
  var runs = [];  // per grasp: its recorded runs, each {info, root, mixer}, the first engine's first
  var mode = 'static', time = 0, playing = false, last = 0;

  function bytes(b64) {
    var s = atob(b64), a = new Uint8Array(s.length);
    for (var i = 0; i < s.length; ++i) a[i] = s.charCodeAt(i);
    return a.buffer;
  }
  function parse(b64) {  // the whole glTF: its scene and its animations
    return new Promise(function (resolve, reject) {
      new THREE.GLTFLoader().parse(bytes(b64), '', resolve, reject);
    });
  }
  function render() { renderer.render(scene, camera); }
  function resize() {
    var w = canvas.clientWidth, h = canvas.clientHeight;
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }
  function roots() {
    var all = [objectRoot].concat(grasps);
    runs.forEach(function (list) { list.forEach(function (r) { all.push(r.root); }); });
    return all;
  }
  function applyToggles() {
    var boxes = document.querySelectorAll('#viewer-toggles input');
    for (var b = 0; b < boxes.length; ++b) {
      var name = boxes[b].getAttribute('data-node');
      roots().forEach(function (root) {
        // In a run the "object" node moves the object's mesh, parts and candidates: the toggle is the mesh's.
        var node = root.getObjectByName(name === 'object' && root !== objectRoot ? 'object-mesh' : name);
        if (node) node.visible = boxes[b].checked;
      });
    }
    render();
  }
  function frame() {  // the camera fitted to the object and the grasp shown, from the front and above
    var box = new THREE.Box3().setFromObject(objectRoot);
    box.expandByObject(grasps[current]);
    var centre = box.getCenter(new THREE.Vector3());
    var radius = 0.5 * box.getSize(new THREE.Vector3()).length();
    var distance = radius / Math.sin(0.5 * camera.fov * Math.PI / 180);
    camera.position.copy(centre).add(new THREE.Vector3(0.55, 0.6, 1.0).normalize().multiplyScalar(distance));
    camera.near = distance / 100;
    camera.far = distance * 10;
    camera.updateProjectionMatrix();
    controls.target.copy(centre);
    controls.update();
  }
  function fixed(v, digits) { return v === null ? '-' : v.toFixed(digits); }
  function figures(g) {
    var rows = g.kind === 'miss'
        ? [['miss', g.miss + ' (the ' + g.variant + ' variant\'s verdict against the dynamic check)']]
        : [['rank', '#' + g.rank]];
    rows = rows.concat([
      ['candidate', g.candidate + ' (' + g.face + ', roll ' + g.roll_deg + ' deg)'],
      ['quasistatic outcome', g.outcome + (g.kind === 'miss' ? ' (' + g.variant + ')' : '')],
      ['quality |o| (N)', g.quality === null ? '-' : g.quality.toPrecision(3)],
      ['epsilon', fixed(g.epsilon, 3)],
      ['contacts', String(g.contacts)],
      ['links touching', String(g.links)],
      ['dynamic verdict', g.verdict],
      ['moved over the hold', g.verdict === 'not run' ? '-' : fixed(g.moved_mm, 1) + ' mm, ' + fixed(g.rotation_deg, 1) + ' deg'],
      ['file', '<a href="' + prefix + g.file + '">' + g.file + '</a>']
    ]);
    document.getElementById('viewer-numbers').innerHTML = rows.map(function (r) {
      return '<tr><th>' + r[0] + '</th><td>' + r[1] + '</td></tr>';
    }).join('');
  }
  function showRuns() {  // the mode's roots: the static grasp over the object, or the grasp's runs
    var engines = document.querySelectorAll('#viewer-runs input');
    objectRoot.visible = mode === 'static';
    grasps.forEach(function (g, k) { g.visible = mode === 'static' && k === current; });
    runs.forEach(function (list, k) {
      list.forEach(function (r, e) { r.root.visible = mode === 'run' && k === current && engines[e].checked; });
    });
  }
  function duration() {
    return Math.max.apply(null, runs[current].map(function (r) { return r.info.duration; }));
  }
  function setTime(t) {  // every run of the grasp shown at time t (s), each held at its own end
    time = Math.min(Math.max(t, 0), duration());
    runs[current].forEach(function (r) { seek(r, time); });
    document.getElementById('viewer-time').value = String(time);
    document.getElementById('viewer-clock').textContent = time.toFixed(2) + ' / ' + duration().toFixed(2) + ' s';
    document.getElementById('viewer-phase').textContent = runs[current].map(function (r) {
      var hold = r.info.hold_from !== null && time >= r.info.hold_from;
      return r.info.engine + ': ' + (hold ? 'hold' : 'closing');
    }).join(', ');
    render();
  }
  function setMode(m) {
    mode = m;
    if (mode === 'static') pause();
    document.getElementById('viewer-static').disabled = mode === 'static';
    showRuns();
    if (mode === 'run') setTime(time); else render();
  }
  function tick(now) {
    if (!playing) return;
    setTime(time + (now - last) / 1000);
    last = now;
    if (time >= duration()) { pause(); return; }
    requestAnimationFrame(tick);
  }
  function play() {
    if (mode !== 'run') setMode('run');
    if (time >= duration()) setTime(0);
    playing = true;
    last = performance.now();
    document.getElementById('viewer-play-button').textContent = 'pause';
    requestAnimationFrame(tick);
  }
  function pause() {
    playing = false;
    document.getElementById('viewer-play-button').textContent = 'play';
  }
  function playBar(i) {  // the play bar of grasp i: hidden without a recorded run
    var bar = document.getElementById('viewer-play'), list = runs[i];
    bar.hidden = list.length === 0;
    if (list.length === 0) return;
    document.getElementById('viewer-time').max = String(duration());
    document.getElementById('viewer-runs').innerHTML = list.map(function (r, e) {
      return '<label><input type="checkbox" checked> ' + r.info.engine + (e > 0 ? ' (translucent)' : '') +
             ': ' + r.info.verdict + '</label>';
    }).join(' ');
    var engines = document.querySelectorAll('#viewer-runs input');
    for (var e = 0; e < engines.length; ++e) engines[e].addEventListener('change', function () { showRuns(); render(); });
  }
  function show(i) {
    current = i;
    pause();
    time = 0;
    playBar(i);
    if (runs[i].length === 0) mode = 'static';
    figures(data.grasps[i]);
    frame();
    applyToggles();
    setMode(mode);
  }
  function run(info, gltf, second) {  // a recorded run: the object's mesh hung on its "object" node
    var root = gltf.scene, node = root.getObjectByName('object');
    var mesh = objectRoot.getObjectByName('object').clone();
    mesh.name = 'object-mesh';
    node.add(mesh);
    ['decomposition', 'candidates'].forEach(function (name) {  // they move with the object too
      var part = objectRoot.getObjectByName(name);
      if (part) node.add(part.clone());
    });
    if (second) {  // the second engine translucent over the first
      root.traverse(function (o) {
        if (!o.material) return;
        o.material = o.material.clone();
        o.material.transparent = true;
        o.material.opacity = 0.35;
        o.material.depthWrite = false;
      });
    }
    var mixer = new THREE.AnimationMixer(root);
    var action = mixer.clipAction(gltf.animations[0]);
    action.setLoop(THREE.LoopOnce);
    action.clampWhenFinished = true;
    action.play();
    mixer.setTime(0);
    root.visible = false;
    scene.add(root);
    return {info: info, root: root, mixer: mixer, action: action};
  }
  function seek(r, t) {  // the run at time t (s), held at its end
    // A LoopOnce action that reached its end is paused (clampWhenFinished) and would stay at the
    // time mixer.setTime gives it, 0: unpaused first.
    r.action.paused = false;
    r.mixer.setTime(Math.min(t, r.info.duration));
  }
  function objectAt(r, t) {  // the run's object node in the world at time t
    seek(r, t);
    r.root.updateMatrixWorld(true);
    return r.root.getObjectByName('object').getWorldPosition(new THREE.Vector3());
  }
  function drawnPixels() {  // pixels of the drawing buffer that are not the white background
    var gl = renderer.getContext(), w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    var px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    var n = 0;
    for (var i = 0; i < px.length; i += 4) if (px[i] < 250 || px[i + 1] < 250 || px[i + 2] < 250) ++n;
    return {drawn: n, total: w * h};
  }
  function dispose(root) {
    scene.remove(root);
    root.traverse(function (o) {
      if (o.geometry) o.geometry.dispose();
      if (o.material) o.material.dispose();
    });
  }
  function clear() {  // the object shown before, removed from the scene
    if (objectRoot) roots().forEach(dispose);
    objectRoot = null;
    grasps = [];
    runs = [];
    current = -1;
    mode = 'static';
    pause();
  }
  function optionText(g) {
    return g.kind === 'miss' ? 'candidate ' + g.candidate + ': ' + g.miss + ' (' + g.verdict + ')'
                             : '#' + g.rank + ': candidate ' + g.candidate + ', ' + g.verdict;
  }
  function build(d, folder) {  // the object of grasps.js `d`, its files in `folder`
    var files = [d.object].concat(d.grasps.map(function (g) { return g.data; }));
    d.grasps.forEach(function (g) { g.runs.forEach(function (r) { files.push(r.data); }); });
    return Promise.all(files.map(parse)).then(function (gltfs) {
      clear();
      data = d;
      prefix = folder;
      objectRoot = gltfs[0].scene;
      scene.add(objectRoot);
      grasps = gltfs.slice(1, 1 + d.grasps.length).map(function (g) { return g.scene; });
      var next = 1 + d.grasps.length;
      runs = d.grasps.map(function (g) {
        return g.runs.map(function (r, e) { return run(r, gltfs[next++], e > 0); });
      });
      grasps.forEach(function (r) {
        // Contacts and cones drawn over the links and the object, as in the pictures.
        ['contacts', 'cones'].forEach(function (name) {
          var node = r.getObjectByName(name);
          if (node) node.traverse(function (o) { if (o.material) { o.material.depthTest = false; o.renderOrder = 1; } });
        });
        scene.add(r);
      });
      var select = document.getElementById('viewer-grasp');
      select.innerHTML = '';
      [['top', 'top grasps'], ['miss', 'misses of the ' + (d.misses_variant || '') + ' verdict']].forEach(function (kind) {
        var group = document.createElement('optgroup');
        group.label = kind[1];
        d.grasps.forEach(function (g, k) {
          if (g.kind !== kind[0]) return;
          var option = document.createElement('option');
          option.value = k;
          option.textContent = optionText(g);
          group.appendChild(option);
        });
        if (group.children.length > 0) select.appendChild(group);
      });
      resize();
      select.value = '0';
      show(0);
      var p = drawnPixels();
      if (failed()) return;
      if (p.drawn === 0) { fail('the canvas is blank after the first frame'); return; }
      var g = d.grasps[0];
      status.textContent = d.scene + ': ' + (g.kind === 'miss' ? 'candidate ' + g.candidate : 'grasp #' + g.rank) +
                           ' shown: ' + p.drawn + ' of ' + p.total + ' pixels drawn. Drag to turn, scroll to zoom, right-drag to pan.';
      status.setAttribute('data-state', 'ok');
      status.setAttribute('data-object', d.scene);
      status.setAttribute('data-pixels', String(p.drawn));
      status.setAttribute('data-grasps', String(d.grasps.length));
      status.setAttribute('data-misses', String(d.grasps.filter(function (x) { return x.kind === 'miss'; }).length));
      status.setAttribute('data-runs', String(runs.reduce(function (n, l) { return n + l.length; }, 0)));
      status.setAttribute('data-engines', String(Math.max.apply(null, runs.map(function (l) { return l.length; }))));
      if (!status.hasAttribute('data-loaded-ms')) status.setAttribute('data-loaded-ms', performance.now().toFixed(0));
    });
  }
  function loadObject(name) {  // the page over several objects: <name>/viewer/grasps.js, added as a script
    return new Promise(function (resolve, reject) {
      var script = document.createElement('script');
      script.src = name + '/viewer/grasps.js';
      script.onload = function () { document.head.removeChild(script); resolve(window.GRASPSIM_VIEWER); };
      script.onerror = function () { reject(new Error(script.src + ' did not load')); };
      document.head.appendChild(script);
    }).then(function (d) { return build(d, name + '/'); });
  }

  // The test hooks (the URL's fragment): #play-test plays the run that moved the object most to
  // its middle, #play-test=dropped the miss that dropped the object furthest to the middle of its
  // hold, #play-test=overlay the grasp whose two engines' objects end furthest apart to the end of
  // the shorter run; each writes what it saw.
  function pickRun(which) {
    var best = null;
    runs.forEach(function (list, i) {
      if (list.length === 0) return;
      var g = data.grasps[i];
      if (which === 'dropped' && !(g.kind === 'miss' && list[0].info.verdict === 'dropped')) return;
      if (which === 'overlay' && list.length < 2) return;
      var r = list[0], moved = objectAt(r, r.info.duration).distanceTo(objectAt(r, 0));
      var score = moved;
      if (which === 'overlay') score = objectAt(r, apartAt(list)).distanceTo(objectAt(list[1], apartAt(list)));
      if (!best || score > best.score) best = {grasp: i, moved: moved, score: score};
    });
    return best;
  }
  function apartAt(list) {  // overlay: where the two engines are compared, the end of the shorter run
    return Math.min(list[0].info.duration, list[1].info.duration);
  }
  function playTest(which) {
    var best = pickRun(which);
    if (!best) { fail('#play-test' + (which ? '=' + which : '') + ': no grasp has such a recorded run'); return; }
    document.getElementById('viewer-grasp').value = String(best.grasp);
    show(best.grasp);
    setMode('run');
    var first = runs[best.grasp][0];
    var start = first.root.getObjectByName('object').getWorldPosition(new THREE.Vector3());
    var hold = first.info.hold_from;
    if (which === 'overlay') setTime(apartAt(runs[best.grasp]));
    else setTime(which === 'dropped' && hold !== null ? hold + 0.5 * (first.info.duration - hold) : 0.5 * duration());
    var shown = first.root.getObjectByName('object').getWorldPosition(new THREE.Vector3());
    var target = time;  // played to the end and back: the same place (a run that ended still seeks)
    setTime(duration());
    setTime(target);
    var again = first.root.getObjectByName('object').getWorldPosition(new THREE.Vector3());
    var p = drawnPixels();
    if (p.drawn === 0) { fail('the canvas is blank mid-run'); return; }
    var visible = runs[best.grasp].filter(function (r) { return r.root.visible; }).length;
    var g = data.grasps[best.grasp];
    status.setAttribute('data-run-grasp', g.kind === 'miss' ? 'miss ' + g.candidate : String(g.rank));
    status.setAttribute('data-run-kind', g.kind);
    status.setAttribute('data-run-verdict', first.info.verdict);
    status.setAttribute('data-run-moved-mm', (1e3 * best.moved).toFixed(3));
    status.setAttribute('data-run-step-mm', (1e3 * shown.distanceTo(start)).toFixed(3));
    status.setAttribute('data-run-replay-mm', (1e3 * again.distanceTo(shown)).toFixed(3));
    status.setAttribute('data-run-time', time.toFixed(3));
    status.setAttribute('data-run-visible', String(visible));
    if (which === 'overlay') status.setAttribute('data-run-apart-mm', (1e3 * best.score).toFixed(3));
    status.setAttribute('data-run-pixels', String(p.drawn));
  }

  // #toggle-test: the object's mesh off, its convex decomposition and the candidate set on; writes
  // how many meshes and lines they show, the pixels drawn, and whether a recorded run carries them.
  function toggleTest() {
    var boxes = document.querySelectorAll('#viewer-toggles input');
    for (var b = 0; b < boxes.length; ++b) {
      var name = boxes[b].getAttribute('data-node');
      if (name === 'object') boxes[b].checked = false;
      if (name === 'decomposition' || name === 'candidates') boxes[b].checked = true;
    }
    applyToggles();
    var counts = {decomposition: 0, candidates: 0};
    Object.keys(counts).forEach(function (name) {
      var node = objectRoot.getObjectByName(name);
      if (node && node.visible) node.traverse(function (o) { if (o.isMesh || o.isLineSegments) counts[name]++; });
    });
    var withRun = runs.filter(function (list) {
      return list.length > 0 && list[0].root.getObjectByName('decomposition');
    }).length;
    status.setAttribute('data-toggle-decomposition', String(counts.decomposition));
    status.setAttribute('data-toggle-candidates', String(counts.candidates));
    status.setAttribute('data-toggle-object', String(objectRoot.getObjectByName('object').visible));
    status.setAttribute('data-toggle-runs', String(withRun));
    status.setAttribute('data-toggle-pixels', String(drawnPixels().drawn));
  }

  var select = document.getElementById('viewer-grasp');
  select.addEventListener('change', function () { show(Number(select.value)); });
  var boxes = document.querySelectorAll('#viewer-toggles input');
  for (var b = 0; b < boxes.length; ++b) boxes[b].addEventListener('change', applyToggles);
  document.getElementById('viewer-play-button').addEventListener('click', function () { if (playing) pause(); else play(); });
  document.getElementById('viewer-static').addEventListener('click', function () { setMode('static'); });
  document.getElementById('viewer-time').addEventListener('input', function (e) {
    pause();
    if (mode !== 'run') setMode('run');
    setTime(Number(e.target.value));
  });
  controls.addEventListener('change', render);
  window.addEventListener('resize', function () { if (objectRoot) { resize(); render(); } });
  var first = objectSelect ? loadObject(objectSelect.value) : build(window.GRASPSIM_VIEWER, '');
  if (objectSelect)
    objectSelect.addEventListener('change', function () {
      status.setAttribute('data-state', 'loading');
      loadObject(objectSelect.value).catch(function (e) { fail(e && e.message ? e.message : String(e)); });
    });
  first.then(function () {
    window.GRASPSIM_TEST = {show: show, setMode: setMode, setTime: setTime, objectAt: objectAt, runs: function () { return runs; }};
    var hash = window.location.hash;
    if (hash === '#play-test') playTest('');
    else if (hash.indexOf('#play-test=') === 0) playTest(hash.slice('#play-test='.length));
    else if (hash === '#toggle-test') toggleTest();
  }).catch(function (e) { fail(e && e.message ? e.message : String(e)); });
})();
)JS";

// The charts' script (report/charts.h): draws each canvas.graspsim-chart with Chart.js.
const char kChartsJs[] = R"JS(// graspsim's charts (report.html, sweep.html): Chart.js 3 from the page's viewer/ folder, no network.
// Each <canvas class="graspsim-chart" data-chart="{...}"> holds its spec: "bar" or "line" (labels,
// series of values with optional notes shown on hover, y_max), or "heatmap" (x_labels, y_labels,
// values[row][column], min, max). After drawing, #charts-status says how many charts were drawn
// and the fewest pixels one of them covers, or the error met.
(function () {
  'use strict';
  var status = document.getElementById('charts-status');
  if (!status) return;
  var fail = window.GRASPSIM_FAIL || function (m) { status.setAttribute('data-state', 'error'); status.textContent = 'error: ' + m; };
  var canvases = document.querySelectorAll('canvas.graspsim-chart');
  if (!window.Chart) {
    status.textContent = 'error: the charting script (viewer/chart.min.js) did not load; the tables show the same figures.';
    status.setAttribute('data-state', 'error');
    return;
  }
  var palette = ['#4878a8', '#e08a3c', '#5aa05a', '#c84848', '#8a6cb4', '#8c6450', '#d07cb8', '#7f7f7f'];
  function axis(title, extra) {
    var a = {title: {display: !!title, text: title || ''}};
    for (var k in extra) a[k] = extra[k];
    return a;
  }
  function lineOrBar(spec) {
    return {
      type: spec.type,
      data: {
        labels: spec.labels,
        datasets: spec.series.map(function (s, i) {
          return {label: s.label, data: s.values, notes: s.notes || null, backgroundColor: palette[i % palette.length],
                  borderColor: palette[i % palette.length], fill: false, spanGaps: true};
        })
      },
      options: {
        scales: {x: axis(spec.x_title, {}), y: axis(spec.y_title, spec.y_max !== undefined ? {min: 0, max: spec.y_max} : {min: 0})},
        plugins: {
          title: {display: true, text: spec.title},
          legend: {display: spec.series.length > 1},
          tooltip: {callbacks: {label: function (c) {
            var v = c.raw === null ? '-' : Number(c.raw).toFixed(spec.digits === undefined ? 2 : spec.digits);
            var note = c.dataset.notes ? ' (' + c.dataset.notes[c.dataIndex] + ')' : '';
            return c.dataset.label + ': ' + v + note;
          }}}
        }
      }
    };
  }
  function colour(v, lo, hi) {  // white to the bars' blue
    var f = hi > lo ? Math.min(Math.max((v - lo) / (hi - lo), 0), 1) : 0;
    var r = Math.round(255 + f * (0x30 - 255)), g = Math.round(255 + f * (0x60 - 255)), b = Math.round(255 + f * (0xa0 - 255));
    return 'rgb(' + r + ',' + g + ',' + b + ')';
  }
  function heatmap(spec) {
    var points = [], nx = spec.x_labels.length, ny = spec.y_labels.length;
    spec.values.forEach(function (row, y) { row.forEach(function (v, x) { if (v !== null) points.push({x: x, y: y, v: v}); }); });
    function half(c) {  // a 'rect' point of radius r is a square of side r * sqrt(2): one cell
      var a = c.chart.chartArea;
      return a ? 0.97 * Math.min(a.width / nx, a.height / ny) / Math.SQRT2 : 8;
    }
    function ticks(labels) {  // a tick at each cell's centre, named by its label
      return function (scale) { scale.ticks = labels.map(function (l, i) { return {value: i, label: l}; }); };
    }
    return {
      type: 'scatter',
      data: {datasets: [{label: spec.scale_title, data: points, pointStyle: 'rect', radius: half, hoverRadius: half,
                         borderColor: '#999', borderWidth: 0.5,
                         backgroundColor: function (c) { return c.raw ? colour(c.raw.v, spec.min, spec.max) : '#fff'; }}]},
      options: {
        scales: {
          x: axis(spec.x_title, {min: -0.5, max: nx - 0.5, afterBuildTicks: ticks(spec.x_labels),
                                 ticks: {callback: function (v) { return spec.x_labels[v]; }}, grid: {display: false}}),
          y: axis(spec.y_title, {min: -0.5, max: ny - 0.5, afterBuildTicks: ticks(spec.y_labels),
                                 ticks: {callback: function (v) { return spec.y_labels[v]; }}, grid: {display: false}})
        },
        plugins: {
          title: {display: true, text: spec.title},
          legend: {display: false},
          tooltip: {callbacks: {label: function (c) {
            return spec.x_title + ' ' + spec.x_labels[c.raw.x] + ', ' + spec.y_title + ' ' + spec.y_labels[c.raw.y] + ': ' +
                   spec.scale_title + ' ' + c.raw.v.toFixed(3);
          }}}
        }
      }
    };
  }
  function covered(canvas) {  // pixels the chart drew (not transparent)
    var px = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data, n = 0;
    for (var i = 3; i < px.length; i += 4) if (px[i] > 0) ++n;
    return n;
  }
  try {
    var fewest = null;
    for (var i = 0; i < canvases.length; ++i) {
      var spec = JSON.parse(canvases[i].getAttribute('data-chart'));
      var config = spec.type === 'heatmap' ? heatmap(spec) : lineOrBar(spec);
      config.options.animation = false;  // drawn at once: the page's first frame holds every chart
      config.options.responsive = false;
      new Chart(canvases[i].getContext('2d'), config);
      var n = covered(canvases[i]);
      if (n === 0) { fail('chart ' + (i + 1) + ' (' + spec.title + ') is blank'); return; }
      fewest = fewest === null ? n : Math.min(fewest, n);
    }
    if (status.getAttribute('data-state') === 'error') return;
    status.textContent = canvases.length + ' charts drawn (hover for the values; the tables beside them hold the same figures).';
    status.setAttribute('data-state', 'ok');
    status.setAttribute('data-charts', String(canvases.length));
    status.setAttribute('data-fewest-pixels', String(fewest === null ? 0 : fewest));
  } catch (e) {
    fail(e && e.message ? e.message : String(e));
  }
})();
)JS";

std::string Base64(const std::string& bytes) {
  static const char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t v = uint32_t(uint8_t(bytes[i])) << 16;
    if (i + 1 < bytes.size()) v |= uint32_t(uint8_t(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) v |= uint8_t(bytes[i + 2]);
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kDigits[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[v & 63] : '=';
  }
  return out;
}

std::string ReadWhole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read (libjs-three, libjs-chart.js)");
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A JSON number for the figures: NaN and infinities (a grasp without a GWS) as null.
nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// A grasp the view shows: a top grasp (its own analysis) or a miss (the misses variant's).
struct Shown {
  const CandidateRecord* record;
  const QsResult* qs;
  std::string kind;  // "top" or "miss"
  std::string miss;  // a miss's kind: "stable, not held" or "held, not stable"
  std::string base;  // its file's name without ".glb": grasp_01, miss_01
};

std::vector<Shown> ShownGrasps(const SceneRun& run) {
  std::vector<Shown> shown;
  char name[32];
  for (int i : run.top) {
    const CandidateRecord& r = run.records[i];
    std::snprintf(name, sizeof(name), "grasp_%02d", r.rank);
    shown.push_back({&r, &r.qs, "top", "", name});
  }
  if (const VariantScore* misses = MissesScore(run)) {
    int n = 0;
    auto add = [&](const VerdictMiss& m, const char* kind) {
      std::snprintf(name, sizeof(name), "miss_%02d", ++n);
      shown.push_back({&run.records[m.record], &m.qs, "miss", kind, name});
    };
    for (const VerdictMiss& m : misses->stable_dropped) add(m, "stable, not held");
    for (const VerdictMiss& m : misses->unstable_held) add(m, "held, not stable");
  }
  return shown;
}

// The page's error hook, the first script of the page: any error, rejected promise or
// console.error, the libraries' own included, sets <html data-error> and ends in the first status
// line the page has (#viewer-status, else #charts-status).
const char kErrorHook[] = R"JS(<script>(function () {
  function fail(message) {
    var root = document.documentElement;
    if (!root.hasAttribute('data-error')) root.setAttribute('data-error', message);
    var status = document.getElementById('viewer-status') || document.getElementById('charts-status');
    if (!status || status.getAttribute('data-state') === 'error') return;
    status.textContent = 'error: ' + message;
    status.setAttribute('data-state', 'error');
  }
  window.GRASPSIM_FAIL = fail;
  window.addEventListener('error', function (e) { fail(e.message); });
  window.addEventListener('unhandledrejection', function (e) { fail(String(e.reason)); });
  var consoleError = console.error;
  console.error = function () { fail(Array.prototype.join.call(arguments, ' ')); consoleError.apply(console, arguments); };
})();</script>
)JS";

// The view's section: `chooser` (an object selector, or nothing) ahead of the grasp selector.
std::string ViewerSection(const std::string& heading, const std::string& chooser, const std::string& viewer_dir,
                          bool own_grasps) {
  std::string s = "<h2>" + heading + "</h2>\n<div id=\"viewer\">\n<p id=\"viewer-controls\">" + chooser +
                  "<label>grasp <select id=\"viewer-grasp\"></select></label> <span id=\"viewer-toggles\">";
  // Shown at first: the grasp; the dynamics body and the candidate set on demand.
  const char* const toggles[][3] = {{"object", "object", " checked"},
                                    {"hand", "hand", " checked"},
                                    {"contacts", "contacts and normals", " checked"},
                                    {"cones", "friction cones", " checked"},
                                    {"palm_frame", "palm frame", " checked"},
                                    {"decomposition", "convex decomposition", ""},
                                    {"candidates", "candidate set", ""}};
  for (const auto& [node, label, checked] : toggles)
    s += std::string("<label><input type=\"checkbox\" data-node=\"") + node + "\"" + checked + "> " + label + "</label> ";
  s += "</span></p>\n<p id=\"viewer-play\" hidden><button type=\"button\" id=\"viewer-play-button\">play</button> "
       "<label>dynamic check <input type=\"range\" id=\"viewer-time\" min=\"0\" max=\"1\" step=\"0.02\" value=\"0\">"
       "</label> <span id=\"viewer-clock\"></span> <span id=\"viewer-phase\"></span> <span id=\"viewer-runs\"></span> "
       "<button type=\"button\" id=\"viewer-static\" disabled>static view</button></p>\n<div class=\"viewer-row\"><canvas id=\"viewer-canvas\"></canvas><table id=\"viewer-numbers\">"
       "</table></div>\n<p id=\"viewer-status\" data-state=\"loading\">The 3D view needs JavaScript and WebGL; the "
       "pictures below show the same grasps.</p>\n</div>\n";
  for (const char* script : {"three.min.js", "GLTFLoader.js", "OrbitControls.js"})
    s += "<script src=\"" + viewer_dir + script + "\"></script>\n";
  if (own_grasps) s += "<script src=\"" + viewer_dir + "grasps.js\"></script>\n";
  s += "<script src=\"" + viewer_dir + "viewer.js\"></script>\n";
  return s;
}

}  // namespace

uintmax_t WriteReportScripts(const std::string& dir, bool viewer) {
  RemoveStaleTemporaries(dir + "/viewer");
  uintmax_t bytes = 0;
  auto write = [&](const std::string& name, const std::string& content) {
    WriteFileAtomic(dir + "/viewer/" + name, content);
    bytes += content.size();
  };
  if (viewer) write("viewer.js", kViewerJs);
  write("charts.js", kChartsJs);
  for (const auto& [name, source] : kLibraryFiles)
    if (viewer || std::string(name) == "chart.min.js") write(name, ReadWhole(source));
  return bytes;
}

ViewerFiles WriteGraspViewer(const Scene& scene, const SceneRun& run, const std::string& dir,
                             const std::vector<MeshPart>* pieces) {
  ViewerFiles files;
  const std::vector<Shown> shown = ShownGrasps(run);
  if (shown.empty()) return files;
  const auto t0 = std::chrono::steady_clock::now();
  RemoveStaleTemporaries(dir + "/viewer");
  auto write = [&](const std::string& name, const std::string& content) {
    WriteFileAtomic(dir + "/" + name, content);
    files.bytes += content.size();
  };
  std::vector<Candidate> candidates;
  candidates.reserve(run.records.size());
  for (const CandidateRecord& r : run.records) candidates.push_back(r.candidate);
  const std::string object = GltfBytes(ObjectGltf(scene, pieces, candidates), true);
  write("object.glb", object);
  nlohmann::json data;
  data["scene"] = scene.name;
  data["object"] = Base64(object);
  data["grasps"] = nlohmann::json::array();
  if (const VariantScore* misses = MissesScore(run)) data["misses_variant"] = misses->name;
  GraspGltfOptions hand_only;
  hand_only.object = false;
  for (const Shown& sh : shown) {
    const CandidateRecord& r = *sh.record;
    const QsResult& qs = *sh.qs;
    const std::string name = sh.base + ".glb";
    const std::string glb = GltfBytes(GraspGltf(scene, qs.palm_in_object, qs.final_q, qs.contacts, hand_only), true);
    write(name, glb);
    ++(sh.kind == "top" ? files.grasps : files.misses);
    nlohmann::json g;
    g["kind"] = sh.kind;
    if (sh.kind == "miss") {
      g["miss"] = sh.miss;
      g["variant"] = data["misses_variant"];
    }
    g["file"] = name;
    g["rank"] = r.rank;
    g["candidate"] = r.candidate.id;
    g["face"] = r.candidate.face;
    g["roll_deg"] = r.candidate.roll_deg;
    g["outcome"] = OutcomeName(qs.outcome);
    g["quality"] = Number(qs.quality);
    g["epsilon"] = Number(qs.epsilon);
    g["contacts"] = qs.contacts.size();
    g["links"] = qs.num_links;
    g["verdict"] = r.has_dynamics ? VerdictName(r.dyn.verdict) : "not run";
    g["moved_mm"] = Number(r.dyn.displacement * 1e3);
    g["rotation_deg"] = Number(r.dyn.rotation_deg);
    g["data"] = Base64(glb);
    g["runs"] = nlohmann::json::array();
    // The recorded dynamic check (PipelineOptions::record_hz): each engine's run, Bullet first;
    // kept only here (the page's one copy: a run without the object's mesh is no file to open
    // alone, and render --dynamics -o writes a whole one).
    const std::vector<DynamicResult> single{r.dyn};
    const std::vector<DynamicResult>& runs = r.dyn.engines.empty() ? single : r.dyn.engines;
    for (const DynamicResult& d : runs) {
      if (!r.has_dynamics || d.samples.empty()) continue;
      const std::string run_glb = GltfBytes(DynamicGltf(scene, r.placement, d.samples, /*with_object=*/false), true);
      ++files.runs;
      nlohmann::json run;
      run["engine"] = d.engine;
      run["verdict"] = VerdictName(d.verdict);
      run["duration"] = d.samples.back().time;
      nlohmann::json hold_from = nullptr;  // the first sample of the hold
      for (const DynamicSample& sample : d.samples)
        if (sample.hold) {
          hold_from = sample.time;
          break;
        }
      run["hold_from"] = hold_from;
      run["moved_mm"] = Number(d.displacement * 1e3);
      run["data"] = Base64(run_glb);
      g["runs"].push_back(std::move(run));
    }
    data["grasps"].push_back(std::move(g));
  }
  write("viewer/grasps.js", "window.GRASPSIM_VIEWER = " + data.dump() + ";\n");
  files.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return files;
}

std::string PageErrorHookHtml() { return kErrorHook; }

std::string GraspViewerHtml(const SceneRun& run) {
  if (ShownGrasps(run).empty()) return "";
  return ViewerSection("The top grasps and the misses in 3D", "", "viewer/", true);
}

std::string CombinedGraspViewerHtml(const std::vector<const SceneRun*>& runs) {
  std::string options;
  for (const SceneRun* r : runs)
    if (!ShownGrasps(*r).empty())
      options += "<option value=\"" + HtmlEscape(r->name) + "\">" + HtmlEscape(r->name) + "</option>";
  if (options.empty()) return "";
  return ViewerSection("The objects' grasps in 3D",
                       "<label>object <select id=\"viewer-object\">" + options + "</select></label> ", "viewer/", false);
}

}  // namespace graspsim
