/* 3D views a reader can turn: the frames of a figure, drawn with three.js, orbit and zoom.
 *
 * The build writes, beside a 3D figure's picture, the plain numbers of its scene as JSON
 * (<script type="application/json" class="kinlab-3d">, book/kinlab/view3d.py): frames
 * (rotation matrices, origins), points and lines, in one or more panels, and one scene per
 * state of the widget controls that choose the figure's pictures, if any. When such a figure
 * comes within 200 px of the view (or the page is about to be printed, which keeps the
 * pictures), and the browser has WebGL, this script loads three.js (vendored from npm, see
 * grader/site/build.py) and puts a view in place of the picture:
 *
 * - drag (mouse, or a finger sideways; vertical swipes still scroll the page) to turn it, the
 *   wheel or a pinch to zoom once it has the focus; the arrow keys turn it, + and - zoom, and
 *   a button resets the camera;
 * - the controls of the widget above it (sliders, toggle buttons) choose its scene: the
 *   frames change, the camera stays;
 * - a focusable, named control (role "application") described by the text under it (the
 *   picture's alt text: what it shows, in this state); the book's axis colours, and lighter
 *   ones in dark mode.
 *
 * Without WebGL, or if three.js cannot load, nothing changes: the picture stays (and in print,
 * site.css shows the picture instead of the view). Test hooks on the view element:
 * data-camera ("azimuth elevation distance", degrees and units), data-state (the scene shown).
 */
(function () {
  "use strict";
  var me = document.currentScript;
  var sources = document.querySelectorAll('script.kinlab-3d[type="application/json"]');
  if (!me || !sources.length) {
    return;
  }
  var here = new URL(".", me.src);
  var loading = null;

  function three() {
    if (!loading) {
      loading = Promise.all([
        import(new URL("vendor/three/three.module.min.js", here).href),
        import(new URL("vendor/three/OrbitControls.js", here).href)
      ]).then(function (m) { return {T: m[0], OrbitControls: m[1].OrbitControls}; });
    }
    return loading;
  }

  function hasWebGL() {
    try {
      var c = document.createElement("canvas");
      return !!(window.WebGLRenderingContext && (c.getContext("webgl2") || c.getContext("webgl")));
    } catch (e) {
      return false;
    }
  }

  // The book's axis colours (kinlab.draw.AXIS_STYLE, Okabe-Ito) and lighter ones on a dark page.
  var PALETTES = {
    light: {axes: ["#D55E00", "#009E73", "#0072B2"], ink: "#000000", point: "#CC79A7",
            grid: "#cccccc", line: "#000000"},
    dark: {axes: ["#FF8F4F", "#3FD6A6", "#6CC4F5"], ink: "#e6e6e6", point: "#E89BC6",
           grid: "#555555", line: "#d0d0d0"}
  };
  var AXES = ["x", "y", "z"];
  var DEG = Math.PI / 180;

  function dark() {
    return document.documentElement.dataset.theme === "dark";
  }

  var serial = 0;

  function View(source, lib) {
    var T = lib.T;
    var data = JSON.parse(source.textContent);
    data.states.forEach(function (st) {  // the defaults view3d.py leaves out
      st.panels.forEach(function (items) {
        items.forEach(function (it) {
          if (it.kind === "frame") {
            it.o = it.o || [0, 0, 0];
            it.name = it.name || "";
            it.scale = it.scale === undefined ? 1 : it.scale;
            it.alpha = it.alpha === undefined ? 1 : it.alpha;
          }
        });
      });
    });
    var cell = source.closest(".cell_output") || source.parentElement;
    var output = source.closest(".output") || source;
    var driven = data.controls.length > 0;
    var named = data.poster ? document.getElementById(data.poster) : null;
    var poster = named ? (named.tagName === "IMG" ? named : named.querySelector("img")) : null;
    if (!driven && !poster) {
      throw new Error("no picture with the id " + data.poster + " for the 3D view");
    }
    var sizeFrom = poster ? [+poster.getAttribute("width") || poster.naturalWidth,
                             +poster.getAttribute("height") || poster.naturalHeight]
      : [data.width || 300, Math.round((data.width || 300) * (data.aspect || 1))];
    var id = "kinlab-3d-" + (++serial);

    // --- the elements ---------------------------------------------------------------------
    var figure = document.createElement("div");
    figure.className = "kinlab-3d-figure";
    figure.style.width = "min(100%, " + sizeFrom[0] + "px)";
    var view = document.createElement("div");
    view.className = "kinlab-3d-view";
    view.id = id;
    view.tabIndex = 0;
    view.setAttribute("role", "application");
    view.setAttribute("aria-roledescription", "3D view");
    view.setAttribute("aria-label", data.label + ". Drag it, or use the arrow keys, to turn "
                      + "it; plus and minus zoom.");
    view.setAttribute("aria-describedby", id + "-text");
    view.style.aspectRatio = sizeFrom[0] + " / " + sizeFrom[1];
    var canvas = document.createElement("canvas");
    canvas.setAttribute("aria-hidden", "true");
    view.appendChild(canvas);
    var n = data.states[0].panels.length;
    var cols = data.cols || n;
    var rows = Math.ceil(n / cols);
    var titles = null;
    if (data.titles.length) {
      titles = document.createElement("div");
      titles.className = "kinlab-3d-titles";
      titles.setAttribute("aria-hidden", "true");
      titles.style.gridTemplateColumns = "repeat(" + cols + ", 1fr)";
      titles.style.gridTemplateRows = "repeat(" + rows + ", 1fr)";
      data.titles.forEach(function (t, k) {
        var s = document.createElement("span");
        s.textContent = t;
        if (data.rows && k % cols === 0 && data.rows[k / cols]) {
          var r = document.createElement("span");
          r.className = "kinlab-3d-row";
          r.textContent = data.rows[k / cols];
          s.appendChild(r);
        }
        titles.appendChild(s);
      });
      view.appendChild(titles);
    }
    var reset = document.createElement("button");
    reset.type = "button";
    reset.className = "kinlab-3d-reset";
    reset.textContent = "Reset view";
    reset.setAttribute("aria-controls", id);
    var text = document.createElement("p");
    text.className = "kinlab-3d-text";
    text.id = id + "-text";
    // The hint and the reset button sit inside the view, which takes the picture's box: the
    // text around it does not move when the view replaces the picture. The description is the
    // view's (aria-describedby); under a figure it is the caption's twin, so it is shown only
    // under a widget's view, where it tells the state (the picture showed it, a matrix say).
    var hint = document.createElement("span");
    hint.className = "kinlab-3d-hint";
    hint.textContent = "drag or arrow keys: turn · +/−: zoom";
    hint.setAttribute("aria-hidden", "true");
    var stage = document.createElement("div");
    stage.className = "kinlab-3d-stage";
    stage.appendChild(view);
    stage.appendChild(hint);
    stage.appendChild(reset);
    figure.appendChild(stage);
    figure.appendChild(text);
    if (!driven) {
      text.classList.add("kinlab-3d-hidden-text");
    }

    // --- three.js: one renderer, one camera shared by every panel -------------------------
    var renderer = new T.WebGLRenderer({canvas: canvas, antialias: true, alpha: true});
    renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    renderer.setScissorTest(true);
    var extent = data.extent;
    var centre = new T.Vector3().fromArray(data.centre);
    var camera = new T.PerspectiveCamera(30, 1, 0.05 * extent, 60 * extent);
    camera.up.set(0, 0, 1);
    var elev = data.camera[0] * DEG, azim = data.camera[1] * DEG;
    var distance = 4.8 * extent;
    camera.position.set(Math.cos(elev) * Math.cos(azim), Math.cos(elev) * Math.sin(azim),
                        Math.sin(elev)).multiplyScalar(distance).add(centre);
    camera.lookAt(centre);
    var controls = new lib.OrbitControls(camera, view);
    controls.target.copy(centre);
    controls.enablePan = false;
    controls.enableZoom = false;  // the wheel scrolls the page until the view has the focus
    controls.minDistance = 1.5 * extent;
    controls.maxDistance = 15 * extent;
    controls.update();
    controls.saveState();
    view.style.touchAction = "pan-y";  // a vertical swipe scrolls the page, a sideways drag turns

    var scenes = [];
    for (var k = 0; k < n; k++) {
      scenes.push(new T.Scene());
    }
    var cache = {};

    function material(kind, color, alpha) {
      var key = kind + color + alpha;
      if (!cache[key]) {
        cache[key] = new T.MeshBasicMaterial({color: color, transparent: alpha < 1,
                                              opacity: alpha, depthWrite: alpha >= 1});
      }
      return cache[key];
    }
    var shaft = new T.CylinderGeometry(0.014 * extent, 0.014 * extent, 1, 10, 1);
    var head = new T.ConeGeometry(0.045 * extent, 0.14 * extent, 16);
    var ball = new T.SphereGeometry(1, 16, 12);
    var up = new T.Vector3(0, 1, 0);

    function stick(group, a, b, mat, geometry) {
      var d = new T.Vector3().subVectors(b, a);
      var m = new T.Mesh(geometry || shaft, mat);
      m.position.copy(a).addScaledVector(d, 0.5);
      m.scale.set(1, d.length(), 1);
      m.quaternion.setFromUnitVectors(up, d.clone().normalize());
      group.add(m);
    }

    function label(group, main, sub, color, alpha, at) {
      var key = "label" + main + "|" + sub + color + alpha;
      if (!cache[key]) {
        var c = document.createElement("canvas");
        c.width = 128;
        c.height = 64;
        var g = c.getContext("2d");
        g.fillStyle = color;
        g.textBaseline = "alphabetic";
        g.font = "italic 44px serif";
        var w = g.measureText(main).width;
        g.font = "30px serif";
        var ws = sub ? g.measureText(sub).width + 2 : 0;
        var x0 = (128 - w - ws) / 2;
        g.font = "italic 44px serif";
        g.fillText(main, x0, 42);
        if (sub) {
          g.font = "30px serif";
          g.fillText(sub, x0 + w + 2, 54);
        }
        var tex = new T.CanvasTexture(c);
        tex.colorSpace = T.SRGBColorSpace;
        cache[key] = new T.SpriteMaterial({map: tex, transparent: true, opacity: alpha,
                                           depthWrite: false});
      }
      var s = new T.Sprite(cache[key]);
      s.position.copy(at);
      s.scale.set(0.36 * extent, 0.18 * extent, 1);
      group.add(s);
    }

    function dashes(group, a, b, mat, on, off) {
      var d = new T.Vector3().subVectors(b, a);
      var len = d.length();
      d.normalize();
      for (var t = 0; t < len - 1e-6; t += on + off) {
        stick(group, a.clone().addScaledVector(d, t),
              a.clone().addScaledVector(d, Math.min(t + on, len)), mat);
      }
    }

    function drawFrame(group, item, pal) {
      var o = new T.Vector3().fromArray(item.o);
      var R = item.R;
      // a pale frame over the dark page: blended with black it would be too dim to read
      var alpha = pal === PALETTES.dark ? Math.min(1, 1.5 * item.alpha) : item.alpha;
      for (var j = 0; j < 3; j++) {
        var dir = new T.Vector3(R[j], R[3 + j], R[6 + j]);
        var color = pal.axes[j];
        var mat = material("mesh", color, alpha);
        var base = o.clone().addScaledVector(dir, item.scale - 0.13 * extent);
        if (j === 0) {
          stick(group, o, base, mat);
        } else if (j === 1) {
          dashes(group, o, base, mat, 0.09 * extent, 0.055 * extent);
        } else {
          dashes(group, o, base, mat, 0.03 * extent, 0.045 * extent);
        }
        var cone = new T.Mesh(head, mat);
        cone.position.copy(o).addScaledVector(dir, item.scale - 0.07 * extent);
        cone.quaternion.setFromUnitVectors(up, dir);
        group.add(cone);
        label(group, AXES[j], item.name, color, alpha,
              o.clone().addScaledVector(dir, item.scale + 0.17 * extent));
      }
      var dot = new T.Mesh(ball, material("mesh", pal.ink, alpha));
      dot.scale.setScalar(0.028 * extent);
      dot.position.copy(o);
      group.add(dot);
    }

    function drawPoint(group, item, pal) {
      var p = new T.Vector3().fromArray(item.p);
      var dot = new T.Mesh(ball, material("mesh", pal.point, 1));
      dot.scale.setScalar(0.045 * extent);
      dot.position.copy(p);
      group.add(dot);
      if (item.name) {
        label(group, item.name, "", pal.point, 1, p.clone().add(
          new T.Vector3(0, 0, 0.2 * extent)));
      }
    }

    function drawLine(group, item, pal) {
      var geo = new T.BufferGeometry().setFromPoints([new T.Vector3().fromArray(item.a),
                                                      new T.Vector3().fromArray(item.b)]);
      var key = "line" + item.style + pal.line;
      if (!cache[key]) {
        cache[key] = item.style === "solid" ? new T.LineBasicMaterial({color: pal.line})
          : new T.LineDashedMaterial({color: pal.line,
                                      dashSize: (item.style === "dotted" ? 0.02 : 0.08) * extent,
                                      gapSize: 0.04 * extent});
      }
      var l = new T.Line(geo, cache[key]);
      l.computeLineDistances();
      l.userData.disposable = true;
      group.add(l);
    }

    function grid(scene, pal) {  // faint: up from down
      var g = new T.GridHelper(2 * extent, 4, pal.grid, pal.grid);
      g.material.transparent = true;
      g.material.opacity = 0.7;
      g.rotation.x = Math.PI / 2;
      g.position.set(centre.x, centre.y, 0);  // the x-y plane of the reference frame
      g.userData.disposable = true;
      scene.add(g);
    }

    var state = -1;

    function show(index, force) {
      if (index === state && !force) {
        return;
      }
      state = index;
      var pal = PALETTES[dark() ? "dark" : "light"];
      data.states[index].panels.forEach(function (items, k) {
        var scene = scenes[k];
        scene.traverse(function (o) {
          if (o.userData.disposable) {
            o.geometry.dispose();
          }
        });
        scene.clear();
        var group = new T.Group();
        grid(scene, pal);
        items.forEach(function (item) {
          if (item.kind === "frame") {
            drawFrame(group, item, pal);
          } else if (item.kind === "point") {
            drawPoint(group, item, pal);
          } else if (item.kind === "line") {
            drawLine(group, item, pal);
          }
        });
        scene.add(group);
      });
      text.textContent = data.states[index].text;
      view.dataset.state = String(index);
      render();
    }

    // --- drawing on demand ---------------------------------------------------------------
    var width = 0, height = 0, queued = false;

    // Panels without row labels reflow on a narrow screen: fewer side by side (a divisor of
    // their number, each at least 170 px wide), each 0.6 as high as wide.
    var reflow = n > 1 && !(data.rows && data.rows.length);
    var cols0 = cols;

    function resize() {
      var r = view.getBoundingClientRect();
      width = Math.max(1, Math.round(r.width));
      if (reflow) {
        var c = cols0;
        while (c > 1 && (width / c < 170 || n % c !== 0)) {
          c--;
        }
        if (c !== cols) {
          cols = c;
          rows = Math.ceil(n / cols);
          var ratio = c === cols0 ? sizeFrom[0] + " / " + sizeFrom[1]
            : cols + " / " + (rows * 0.6).toFixed(3);
          view.style.aspectRatio = ratio;
          if (titles) {
            titles.style.gridTemplateColumns = "repeat(" + cols + ", 1fr)";
            titles.style.gridTemplateRows = "repeat(" + rows + ", 1fr)";
          }
          r = view.getBoundingClientRect();
        }
      }
      height = Math.max(1, Math.round(r.height));
      renderer.setSize(width, height, false);
      var aspect = (width / cols) / (height / rows);
      camera.aspect = aspect;
      // the same scene width whatever the shape: a tall panel gets a wider vertical angle
      camera.fov = aspect >= 1 ? 30 : 2 * Math.atan(Math.tan(15 * DEG) / aspect) / DEG;
      camera.updateProjectionMatrix();
      render();
    }

    function draw() {
      queued = false;
      var w = width / cols, h = height / rows;
      for (var k = 0; k < n; k++) {
        var x = (k % cols) * w, y = height - (Math.floor(k / cols) + 1) * h;
        renderer.setViewport(x, y, w, h);
        renderer.setScissor(x, y, w, h);
        renderer.render(scenes[k], camera);
      }
      var off = new T.Vector3().subVectors(camera.position, controls.target);
      var r = off.length();
      view.dataset.camera = [Math.atan2(off.y, off.x) / DEG, Math.asin(off.z / r) / DEG]
        .map(function (v) { return v.toFixed(1); }).join(" ") + " " + r.toFixed(2);
    }

    function render() {
      if (!queued) {
        queued = true;
        requestAnimationFrame(draw);
      }
    }

    controls.addEventListener("change", render);
    new ResizeObserver(resize).observe(view);

    // --- the keyboard: arrows turn, + and - zoom ------------------------------------------
    function turn(dAzim, dElev, factor) {
      var off = new T.Vector3().subVectors(camera.position, controls.target);
      var r = off.length();
      var a = Math.atan2(off.y, off.x) + dAzim;
      var e = Math.max(-85 * DEG, Math.min(85 * DEG, Math.asin(off.z / r) + dElev));
      r = Math.max(controls.minDistance, Math.min(controls.maxDistance, r * factor));
      camera.position.set(Math.cos(e) * Math.cos(a), Math.cos(e) * Math.sin(a), Math.sin(e))
        .multiplyScalar(r).add(controls.target);
      controls.update();
    }

    view.addEventListener("keydown", function (event) {
      var step = event.shiftKey ? 45 * DEG : 15 * DEG;
      var moves = {ArrowLeft: [-step, 0, 1], ArrowRight: [step, 0, 1], ArrowUp: [0, step, 1],
                   ArrowDown: [0, -step, 1], "+": [0, 0, 1 / 1.2], "=": [0, 0, 1 / 1.2],
                   "-": [0, 0, 1.2], "_": [0, 0, 1.2]};
      var m = moves[event.key];
      if (!m || event.altKey || event.ctrlKey || event.metaKey) {
        return;
      }
      event.preventDefault();
      turn(m[0], m[1], m[2]);
    });
    view.addEventListener("focus", function () { controls.enableZoom = true; });
    view.addEventListener("blur", function () { controls.enableZoom = false; });
    view.addEventListener("pointerdown", function () { view.focus({preventScroll: true}); });
    function hintDone() {  // the hint has been read: it no longer covers the drawing
      hint.hidden = true;
    }
    view.addEventListener("pointerdown", hintDone, {once: true});
    view.addEventListener("keydown", hintDone, {once: true});
    reset.addEventListener("click", function () {
      controls.reset();
      render();
    });

    // --- the widget's controls choose the scene -------------------------------------------
    function chosen() {
      var found = [];
      cell.querySelectorAll(".widget-slider .noUi-handle, .widget-toggle-buttons")
        .forEach(function (el) {
          if (el.classList.contains("noUi-handle")) {
            found.push(parseInt(el.getAttribute("aria-valuenow"), 10));
          } else {
            found.push(Array.prototype.findIndex.call(el.querySelectorAll("button"),
              function (b) { return b.classList.contains("mod-active"); }));
          }
        });
      if (found.length !== data.controls.length) {
        return null;
      }
      var index = 0;
      for (var i = 0; i < found.length; i++) {
        if (!(found[i] >= 0 && found[i] < data.controls[i])) {
          return null;
        }
        index = index * data.controls[i] + found[i];
      }
      return index;
    }

    function initialState() {
      var index = 0;
      data.initial.forEach(function (v, i) { index = index * data.controls[i] + v; });
      return index;
    }

    if (driven) {
      var pending = false;
      new MutationObserver(function () {
        if (!pending) {
          pending = true;
          Promise.resolve().then(function () {
            pending = false;
            var index = chosen();
            if (index !== null) {
              show(index);
            }
          });
        }
      }).observe(cell, {subtree: true, childList: true, attributes: true,
                        attributeFilter: ["aria-valuenow", "class"]});
    }
    new MutationObserver(function () { show(state, true); })
      .observe(document.documentElement, {attributes: true, attributeFilter: ["data-theme"]});

    // --- in place of the picture ----------------------------------------------------------
    if (poster) {
      var shown = poster.closest("a.kinlab-full-size") || poster;
      shown.classList.add("kinlab-3d-poster");
      shown.parentElement.insertBefore(figure, shown);
    } else {
      cell.classList.add("kinlab-3d-driven");
      output.parentElement.insertBefore(figure, output);
    }
    show(driven ? (chosen() === null ? initialState() : chosen()) : 0, true);
    resize();
  }

  function start(source) {
    if (source.dataset.started) {
      return;
    }
    source.dataset.started = "1";
    if (!hasWebGL()) {
      return;  // the picture stays: it is the poster and the fallback
    }
    three().then(function (lib) {
      new View(source, lib);
    }).catch(function (err) {
      console.warn("frames3d.js: the 3D view could not start; the picture stays.", err);
    });
  }

  if ("IntersectionObserver" in window) {
    var near = new IntersectionObserver(function (entries) {
      entries.forEach(function (e) {
        if (e.isIntersecting) {
          near.unobserve(e.target);
          start(e.target.kinlabSource);
        }
      });
    }, {rootMargin: "200px 0px 200px 0px"});
    sources.forEach(function (s) {
      var poster = s.dataset.poster;  // the JSON is read only when the figure comes near
      var target = (poster && document.getElementById(poster))
        || s.closest(".cell_output") || s.parentElement;
      target.kinlabSource = s;
      near.observe(target);
    });
  } else {
    sources.forEach(start);
  }
})();
