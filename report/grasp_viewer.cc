#include "report/grasp_viewer.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "render/gltf.h"
#include "report/grasp_gltf.h"

namespace graspsim {
namespace {

// Debian's libjs-three (found by CMake): the library and the two example scripts the viewer uses,
// as non-module scripts (examples/js/) that extend the global THREE, so they run from file://.
const char* const kThreeFiles[][2] = {
    {"three.min.js", GRASPSIM_THREE_JS_DIR "/three.min.js"},
    {"GLTFLoader.js", GRASPSIM_THREE_JS_DIR "/examples/js/loaders/GLTFLoader.js"},
    {"OrbitControls.js", GRASPSIM_THREE_JS_DIR "/examples/js/controls/OrbitControls.js"},
};

// The page's script: loads the object and the grasps from grasps.js, shows one grasp at a time
// (its static posture, or its recorded dynamic runs on the play bar), and reports its first frame
// (or the first error) in #viewer-status. With the URL's fragment #play-test it also plays the run
// that moved the object most and writes what it saw into the status line's data-run-* attributes.
const char kViewerJs[] = R"JS(// graspsim's 3D view of the top grasps (report.html): three.js r111, no network.
(function () {
  'use strict';
  var status = document.getElementById('viewer-status');
  var fail = window.GRASPSIM_FAIL;  // the page's error hook (GraspViewerHtml), set before any script
  function failed() { return status.getAttribute('data-state') === 'error'; }
  var data = window.GRASPSIM_VIEWER;
  if (!fail || !window.THREE || !THREE.GLTFLoader || !THREE.OrbitControls || !data) {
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
  function applyToggles() {
    var boxes = document.querySelectorAll('#viewer-toggles input');
    for (var b = 0; b < boxes.length; ++b) {
      var name = boxes[b].getAttribute('data-node');
      var roots = [objectRoot].concat(grasps);
      runs.forEach(function (list) { list.forEach(function (r) { roots.push(r.root); }); });
      roots.forEach(function (root) {
        var node = root.getObjectByName(name);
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
  function figures(g) {
    var rows = [
      ['rank', '#' + g.rank],
      ['candidate', g.candidate + ' (' + g.face + ', roll ' + g.roll_deg + ' deg)'],
      ['quasistatic outcome', g.outcome],
      ['quality |o| (N)', g.quality.toPrecision(3)],
      ['epsilon', g.epsilon.toFixed(3)],
      ['contacts', String(g.contacts)],
      ['links touching', String(g.links)],
      ['dynamic verdict', g.verdict],
      ['moved over the hold', g.verdict === 'not run' ? '-' : g.moved_mm.toFixed(1) + ' mm, ' + g.rotation_deg.toFixed(1) + ' deg'],
      ['file', '<a href="' + g.file + '">' + g.file + '</a>']
    ];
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
    runs[current].forEach(function (r) { r.mixer.setTime(Math.min(time, r.info.duration)); });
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
    return {info: info, root: root, mixer: mixer};
  }
  function objectAt(r, t) {  // the run's object node in the world at time t
    r.mixer.setTime(Math.min(t, r.info.duration));
    r.root.updateMatrixWorld(true);
    return r.root.getObjectByName('object').getWorldPosition(new THREE.Vector3());
  }
  function playTest() {  // #play-test: the run that moved the object most, shown mid-run
    var best = null;
    runs.forEach(function (list, i) {
      if (list.length === 0) return;
      var r = list[0], start = objectAt(r, 0), moved = objectAt(r, r.info.duration).distanceTo(start);
      if (!best || moved > best.moved) best = {grasp: i, moved: moved};
    });
    if (!best) { fail('#play-test: no grasp has a recorded run'); return; }
    document.getElementById('viewer-grasp').value = String(best.grasp);
    show(best.grasp);
    setMode('run');
    setTime(0.5 * duration());
    var p = drawnPixels();
    if (p.drawn === 0) { fail('the canvas is blank mid-run'); return; }
    status.setAttribute('data-run-grasp', String(data.grasps[best.grasp].rank));
    status.setAttribute('data-run-moved-mm', (1e3 * best.moved).toFixed(3));
    status.setAttribute('data-run-time', time.toFixed(3));
    status.setAttribute('data-run-pixels', String(p.drawn));
  }
  function drawnPixels() {  // pixels of the drawing buffer that are not the white background
    var gl = renderer.getContext(), w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    var px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    var n = 0;
    for (var i = 0; i < px.length; i += 4) if (px[i] < 250 || px[i + 1] < 250 || px[i + 2] < 250) ++n;
    return {drawn: n, total: w * h};
  }

  var files = [data.object].concat(data.grasps.map(function (g) { return g.data; }));
  data.grasps.forEach(function (g) { g.runs.forEach(function (r) { files.push(r.data); }); });
  Promise.all(files.map(parse))
    .then(function (gltfs) {
      objectRoot = gltfs[0].scene;
      scene.add(objectRoot);
      grasps = gltfs.slice(1, 1 + data.grasps.length).map(function (g) { return g.scene; });
      var next = 1 + data.grasps.length;
      runs = data.grasps.map(function (g) {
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
      data.grasps.forEach(function (g, k) {
        var option = document.createElement('option');
        option.value = k;
        option.textContent = '#' + g.rank + ': candidate ' + g.candidate + ', ' + g.verdict;
        select.appendChild(option);
      });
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
      resize();
      show(0);
      var p = drawnPixels();
      if (failed()) return;
      if (p.drawn === 0) { fail('the canvas is blank after the first frame'); return; }
      status.textContent = 'grasp #' + data.grasps[0].rank + ' shown: ' + p.drawn + ' of ' + p.total +
                           ' pixels drawn. Drag to turn, scroll to zoom, right-drag to pan.';
      status.setAttribute('data-state', 'ok');
      status.setAttribute('data-pixels', String(p.drawn));
      controls.addEventListener('change', render);
      window.addEventListener('resize', function () { resize(); render(); });
      window.GRASPSIM_TEST = {show: show, setMode: setMode, setTime: setTime, objectAt: objectAt, runs: runs};
      if (window.location.hash === '#play-test') playTest();
    })
    .catch(function (e) { fail(e && e.message ? e.message : String(e)); });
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
  if (!in) throw std::runtime_error(path + ": cannot read (libjs-three)");
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A JSON number for the figures: NaN and infinities (a grasp without a GWS) as null.
nlohmann::json Number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

ViewerFiles WriteGraspViewer(const Scene& scene, const SceneRun& run, const std::string& dir) {
  ViewerFiles files;
  if (run.top.empty()) return files;
  const auto t0 = std::chrono::steady_clock::now();
  RemoveStaleTemporaries(dir + "/viewer");
  auto write = [&](const std::string& name, const std::string& content) {
    WriteFileAtomic(dir + "/" + name, content);
    files.bytes += content.size();
  };
  GraspGltfOptions only_object;
  only_object.hand = only_object.contacts = only_object.cones = only_object.palm_frame = false;
  const std::string object = GltfBytes(GraspGltf(scene, Pose::Identity(), scene.hand.RestPosture(), {}, only_object), true);
  write("object.glb", object);
  nlohmann::json data;
  data["scene"] = scene.name;
  data["object"] = Base64(object);
  data["grasps"] = nlohmann::json::array();
  GraspGltfOptions hand_only;
  hand_only.object = false;
  for (int i : run.top) {
    const CandidateRecord& r = run.records[i];
    char name[32];
    std::snprintf(name, sizeof(name), "grasp_%02d.glb", r.rank);
    const std::string glb = GltfBytes(GraspGltf(scene, r.qs.palm_in_object, r.qs.final_q, r.qs.contacts, hand_only), true);
    write(name, glb);
    ++files.grasps;
    nlohmann::json g;
    g["file"] = name;
    g["rank"] = r.rank;
    g["candidate"] = r.candidate.id;
    g["face"] = r.candidate.face;
    g["roll_deg"] = r.candidate.roll_deg;
    g["outcome"] = OutcomeName(r.qs.outcome);
    g["quality"] = Number(r.qs.quality);
    g["epsilon"] = Number(r.qs.epsilon);
    g["contacts"] = r.qs.contacts.size();
    g["links"] = r.qs.num_links;
    g["verdict"] = r.has_dynamics ? VerdictName(r.dyn.verdict) : "not run";
    g["moved_mm"] = Number(r.dyn.displacement * 1e3);
    g["rotation_deg"] = Number(r.dyn.rotation_deg);
    g["data"] = Base64(glb);
    g["runs"] = nlohmann::json::array();
    // The recorded dynamic check (PipelineOptions::record_hz): each engine's run, Bullet first.
    const std::vector<DynamicResult> single{r.dyn};
    const std::vector<DynamicResult>& runs = r.dyn.engines.empty() ? single : r.dyn.engines;
    for (const DynamicResult& d : runs) {
      if (!r.has_dynamics || d.samples.empty()) continue;
      std::snprintf(name, sizeof(name), "grasp_%02d_run_%s.glb", r.rank, d.engine.c_str());
      const std::string run_glb = GltfBytes(DynamicGltf(scene, r.placement, d.samples, /*with_object=*/false), true);
      write(name, run_glb);
      ++files.runs;
      nlohmann::json run;
      run["engine"] = d.engine;
      run["verdict"] = VerdictName(d.verdict);
      run["file"] = name;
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
  write("viewer/viewer.js", kViewerJs);
  for (const auto& [name, source] : kThreeFiles) write(std::string("viewer/") + name, ReadWhole(source));
  files.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return files;
}

std::string GraspViewerHtml(const SceneRun& run) {
  if (run.top.empty()) return "";
  std::string s = "<h2>The top grasps in 3D</h2>\n<div id=\"viewer\">\n<p id=\"viewer-controls\"><label>grasp "
                  "<select id=\"viewer-grasp\"></select></label> <span id=\"viewer-toggles\">";
  const char* const toggles[][2] = {{"object", "object"}, {"hand", "hand"}, {"contacts", "contacts and normals"},
                                    {"cones", "friction cones"}, {"palm_frame", "palm frame"}};
  for (const auto& [node, label] : toggles)
    s += std::string("<label><input type=\"checkbox\" data-node=\"") + node + "\" checked> " + label + "</label> ";
  s += "</span></p>\n<p id=\"viewer-play\" hidden><button type=\"button\" id=\"viewer-play-button\">play</button> "
       "<label>dynamic check <input type=\"range\" id=\"viewer-time\" min=\"0\" max=\"1\" step=\"0.02\" value=\"0\">"
       "</label> <span id=\"viewer-clock\"></span> <span id=\"viewer-phase\"></span> <span id=\"viewer-runs\"></span> "
       "<button type=\"button\" id=\"viewer-static\" disabled>static view</button></p>\n<div class=\"viewer-row\"><canvas id=\"viewer-canvas\"></canvas><table id=\"viewer-numbers\">"
       "</table></div>\n<p id=\"viewer-status\" data-state=\"loading\">The 3D view needs JavaScript and WebGL; the "
       "pictures below show the same grasps.</p>\n</div>\n";
  // Any error or console.error from here on, the libraries' own included, ends in #viewer-status.
  s += "<script>(function () {\n"
       "  var status = document.getElementById('viewer-status');\n"
       "  function fail(message) {\n"
       "    if (status.getAttribute('data-state') === 'error') return;\n"
       "    status.textContent = 'error: ' + message;\n"
       "    status.setAttribute('data-state', 'error');\n"
       "  }\n"
       "  window.GRASPSIM_FAIL = fail;\n"
       "  window.addEventListener('error', function (e) { fail(e.message); });\n"
       "  window.addEventListener('unhandledrejection', function (e) { fail(String(e.reason)); });\n"
       "  var consoleError = console.error;\n"
       "  console.error = function () { fail(Array.prototype.join.call(arguments, ' ')); consoleError.apply(console, arguments); };\n"
       "})();</script>\n";
  for (const char* script : {"three.min.js", "GLTFLoader.js", "OrbitControls.js", "grasps.js", "viewer.js"})
    s += std::string("<script src=\"viewer/") + script + "\"></script>\n";
  return s;
}

}  // namespace graspsim
