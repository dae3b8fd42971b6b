// The player of an `aerocosim animate` page: each run's vehicle drawn at the same sim time, side
// by side, with play, pause, scrub and speed. The data (a JSON script element, id "runs") holds
// per run its frames: at each frame time, the segments the vehicle package draws (x0, y0, x1, y1,
// part), as the report's stroboscopic sketch. three.js (WebGL, an orthographic camera) draws them;
// where the browser has no WebGL, a 2D canvas does. The page's state is on <body data-status>:
// "ready" once every panel is drawn, "error: ..." if anything failed. `#t=1.5` in the address
// opens the page paused at that time.
"use strict";

(function () {
  const body = document.body;
  const fail = (what) => {
    body.dataset.status = "error: " + what;
    const note = document.getElementById("note");
    if (note) note.textContent = "error: " + what;
  };
  window.addEventListener("error", (e) => fail(e.message || String(e)));

  const data = JSON.parse(document.getElementById("runs").textContent);
  // body, arm, end effector / propeller axis, free body, and the free body's path so far
  const colours = ["#1f4e9c", "#d2691e", "#2e8b57", "#b22222", "#e9a3a3"];
  const end = Math.max(...data.runs.map((r) => r.t[r.t.length - 1]));
  const ext = data.extent;  // [xmin, xmax, ymin, ymax] over every run, so sizes compare
  let time = 0, playing = false, speed = 1, last = null;

  const frameAt = (run, t) => {  // the last frame at or before t (binary search)
    let lo = 0, hi = run.t.length - 1;
    if (t >= run.t[hi]) return hi;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (run.t[mid] <= t) lo = mid; else hi = mid;
    }
    return lo;
  };

  // A panel per run: a WebGL view through three.js, or a 2D canvas without WebGL.
  // Where a free body (part 3: a thrown object) is at each frame, for the path it has flown.
  for (const run of data.runs)
    run.free = run.frames.map((f) => {
      let x = 0, y = 0, n = 0;
      for (let i = 0; i < f.length; i += 5)
        if (f[i + 4] === 3) x += f[i] + f[i + 2], y += f[i + 1] + f[i + 3], n += 2;
      return n ? [x / n, y / n] : null;
    });
  const withPath = (run, k) => {
    const out = run.frames[k].slice();
    for (let j = 1; j <= k; ++j) {
      const a = run.free[j - 1], b = run.free[j];
      if (a && b) out.push(a[0], a[1], b[0], b[1], 4);
    }
    return out;
  };

  const panels = data.runs.map((run, index) => {
    const div = document.createElement("div");
    div.className = "panel";
    const title = document.createElement("div");
    title.className = "label";
    title.textContent = run.label;
    const canvas = document.createElement("canvas");
    canvas.width = data.width;
    canvas.height = data.height;
    canvas.id = "view" + index;
    const readout = document.createElement("div");
    readout.className = "readout";
    div.append(title, canvas, readout);
    document.getElementById("panels").append(div);
    const flip = run.flip_y ? -1 : 1;
    const y = (v) => flip * v;
    let draw;
    try {
      const renderer = new THREE.WebGLRenderer({canvas, antialias: true, preserveDrawingBuffer: true});
      renderer.setClearColor(0xffffff, 1);
      const scene = new THREE.Scene();
      const [y0, y1] = run.flip_y ? [-ext[3], -ext[2]] : [ext[2], ext[3]];
      const camera = new THREE.OrthographicCamera(ext[0], ext[1], y1, y0, -1, 1);
      const ground = new THREE.BufferGeometry();  // the axes' zero lines, faint
      ground.setAttribute("position", new THREE.Float32BufferAttribute(
          [ext[0], 0, 0, ext[1], 0, 0, 0, y0, 0, 0, y1, 0], 3));
      scene.add(new THREE.LineSegments(ground, new THREE.LineBasicMaterial({color: 0xdddddd})));
      // Each segment as a thin quad (two triangles) 3 px wide: WebGL draws lines 1 px wide only.
      const most = Math.max(1, ...run.frames.map((f) => f.length / 5)) + run.frames.length;
      const geometry = new THREE.BufferGeometry();
      const position = new THREE.Float32BufferAttribute(new Float32Array(most * 18), 3);
      const colour = new THREE.Float32BufferAttribute(new Float32Array(most * 18), 3);
      geometry.setAttribute("position", position);
      geometry.setAttribute("color", colour);
      scene.add(new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({vertexColors: true, side: THREE.DoubleSide})));
      const rgb = colours.map((c) => new THREE.Color(c));
      const half = 1.5 * (ext[1] - ext[0]) / canvas.width;  // half the width, in metres
      draw = (segments) => {
        const n = segments.length / 5;
        for (let i = 0; i < n; ++i) {
          const s = segments.slice(5 * i, 5 * i + 5), c = rgb[s[4]] || rgb[0];
          const ax = s[0], ay = y(s[1]), bx = s[2], by = y(s[3]);
          const len = Math.hypot(bx - ax, by - ay) || 1, nx = -(by - ay) / len * half, ny = (bx - ax) / len * half;
          const corners = [[ax + nx, ay + ny], [ax - nx, ay - ny], [bx - nx, by - ny],
                           [ax + nx, ay + ny], [bx - nx, by - ny], [bx + nx, by + ny]];
          corners.forEach(([px, py], j) => {
            position.setXYZ(6 * i + j, px, py, 0);
            colour.setXYZ(6 * i + j, c.r, c.g, c.b);
          });
        }
        geometry.setDrawRange(0, 6 * n);
        position.needsUpdate = colour.needsUpdate = true;
        renderer.render(scene, camera);
      };
      body.dataset.renderer = "three.js WebGL";
    } catch (e) {  // no WebGL here: the same picture on a 2D canvas
      const g = canvas.getContext("2d");
      const sx = canvas.width / (ext[1] - ext[0]);
      const sy = canvas.height / (ext[3] - ext[2]);
      const px = (v) => (v - ext[0]) * sx;
      const py = (v) => run.flip_y ? (v - ext[2]) * sy : canvas.height - (v - ext[2]) * sy;
      draw = (segments) => {
        g.fillStyle = "#fff";
        g.fillRect(0, 0, canvas.width, canvas.height);
        g.lineWidth = 2;
        for (let i = 0; i < segments.length; i += 5) {
          g.strokeStyle = colours[segments[i + 4]] || colours[0];
          g.beginPath();
          g.moveTo(px(segments[i]), py(segments[i + 1]));
          g.lineTo(px(segments[i + 2]), py(segments[i + 3]));
          g.stroke();
        }
      };
      body.dataset.renderer = "2D canvas (no WebGL: " + e.message + ")";
    }
    return {run, draw, readout};
  });

  const scrub = document.getElementById("scrub");
  const clock = document.getElementById("time");
  const play = document.getElementById("play");
  scrub.max = end;
  scrub.step = data.frame_s;

  const show = () => {
    for (const p of panels) {
      const k = frameAt(p.run, time);
      p.draw(withPath(p.run, k));
      p.readout.textContent = p.run.readouts.map((r) => r.name + " " + r.values[k].toFixed(r.digits) + " " +
                                                          r.unit).join(", ");
    }
    scrub.value = time;
    clock.textContent = "t = " + time.toFixed(3) + " s of " + end.toFixed(3) + " s";
  };
  const tick = (now) => {
    if (!playing) return;
    if (last !== null) time = Math.min(end, time + speed * (now - last) / 1000);
    last = now;
    show();
    if (time >= end) {
      playing = false;
      play.textContent = "play";
    } else {
      requestAnimationFrame(tick);
    }
  };
  play.addEventListener("click", () => {
    playing = !playing;
    play.textContent = playing ? "pause" : "play";
    if (playing) {
      if (time >= end) time = 0;
      last = null;
      requestAnimationFrame(tick);
    }
  });
  scrub.addEventListener("input", () => {
    time = Number(scrub.value);
    show();
  });
  document.getElementById("speed").addEventListener("change", (e) => { speed = Number(e.target.value); });
  const hash = /#t=([0-9.]+)/.exec(location.hash);
  if (hash) time = Math.min(end, Number(hash[1]));
  show();
  body.dataset.status = "ready";
})();
