/* Load a page's Jupyter widgets when a reader nears them, and make their controls speak.
 *
 * The widget code (RequireJS, widgets-config.js and the html-manager's embed-amd.js, 3.6 MB) and
 * the widget state (<page>.widgets.js, written by grader/site/html.py: the frames of every
 * figure) are loaded only when a widget comes within 200 px of the viewport, when a reader
 * follows the "Skip to the interactive figure" link, or before printing. Until then each widget
 * shows its first picture (a poster, removed when the widget has rendered). Everything comes
 * from this site: no CDN, no kernel.
 *
 * Accessibility of the rendered widgets (ipywidgets 8 leaves slider handles unnamed, with the
 * step number as their value): each slider handle is named after the slider's description
 * ("q₁" is read "q1") and its value is the readout in words ("45 degrees").
 */
(function () {
  "use strict";
  var me = document.currentScript;
  var views = document.querySelectorAll('script[type="application/vnd.jupyter.widget-view+json"]');
  if (!me || !views.length) {
    return;
  }
  var here = new URL(".", me.src);
  var state = me.dataset.state ? new URL(me.dataset.state, document.baseURI).href : null;
  var started = null;

  function load(src) {
    return new Promise(function (resolve, reject) {
      var s = document.createElement("script");
      s.src = src;
      s.async = false;
      s.onload = resolve;
      s.onerror = function () { reject(new Error("widgets-loader.js: could not load " + src)); };
      document.head.appendChild(s);
    });
  }

  function start() {
    if (started) {
      return started;
    }
    var chain = Promise.resolve();
    if (state) {
      chain = chain.then(function () { return load(state); }).then(function () {
        var s = document.createElement("script");
        s.type = "application/vnd.jupyter.widget-state+json";
        s.textContent = JSON.stringify(window.kinlabWidgetState);
        document.body.appendChild(s);
      });
    }
    started = chain
      .then(function () { return load(new URL("vendor/requirejs/require.js", here).href); })
      .then(function () { return load(new URL("widgets-config.js", here).href); })
      .then(function () { return load(new URL("vendor/html-manager/embed-amd.js", here).href); });
    started.catch(function (err) { console.error(err); });
    return started;
  }

  // --- speaking controls ---------------------------------------------------------------------
  function spoken(text) {
    return text.trim()
      .replace(/^[-\u2212](?=\d)/, "minus ")
      .replace(/\s*°/g, " degrees")
      .replace(/\brad\/s\b/g, "radians per second")
      .replace(/\bm\/s\b/g, "metres per second");
  }

  function name(text) {
    return (text || "").normalize("NFKC").replace(/\s+/g, " ").trim();
  }

  function label(root) {
    root.querySelectorAll(".widget-slider").forEach(function (slider) {
      var handle = slider.querySelector(".noUi-handle");
      if (!handle) {
        return;
      }
      var description = slider.querySelector(".widget-label");
      var readout = slider.querySelector(".widget-readout");
      var wanted = {"aria-label": name(description && description.textContent) || "value"};
      if (readout && readout.textContent.trim()) {
        wanted["aria-valuetext"] = spoken(readout.textContent);
      }
      Object.keys(wanted).forEach(function (key) {
        if (handle.getAttribute(key) !== wanted[key]) {
          handle.setAttribute(key, wanted[key]);
        }
      });
    });
  }

  // The poster (first picture) goes when its widget has rendered: the html-manager means to
  // remove it itself but compares tagName with "img", which is "IMG" in an HTML page.
  function unposter() {
    document.querySelectorAll("img.kinlab-poster").forEach(function (poster) {
      var area = poster.nextElementSibling;
      var picture = area && area.classList.contains("widget-subarea") && area.querySelector("img");
      if (picture && picture.complete) {
        poster.remove();
      } else if (picture) {
        picture.addEventListener("load", unposter, {once: true});
      }
    });
  }

  var pending = false;
  var speaker = new MutationObserver(function () {
    if (!pending) {
      pending = true;
      Promise.resolve().then(function () {
        pending = false;
        unposter();
        label(document.body);
      });
    }
  });

  // --- when to load ----------------------------------------------------------------------------
  var targets = Array.prototype.map.call(views, function (view, i) {
    var box = view.parentElement;
    if (box && !box.id) {
      box.id = "interactive-figure-" + (i + 1);
    }
    return box;
  }).filter(Boolean);

  if ("IntersectionObserver" in window) {
    var near = new IntersectionObserver(function (entries) {
      if (entries.some(function (e) { return e.isIntersecting; })) {
        near.disconnect();
        start();
      }
    }, {rootMargin: "0px 0px 200px 0px"});  // 200 px before it scrolls into view
    targets.forEach(function (t) { near.observe(t); });
  } else {
    start();
  }
  window.addEventListener("beforeprint", start);

  function firstControl(box) {
    return box.querySelector(".noUi-handle, .widget-toggle-buttons button, select, input");
  }

  function skipToFigure(event) {
    event.preventDefault();
    var box = targets[0];
    box.scrollIntoView({block: "start"});
    start().then(function () {
      return new Promise(function (resolve) {
        var tries = 0;
        (function poll() {
          var control = firstControl(box);
          if (control || ++tries > 200) {
            resolve(control);
          } else {
            setTimeout(poll, 50);
          }
        })();
      });
    }).then(function (control) {
      if (control) {
        control.focus();
      }
    });
  }

  function setup() {
    speaker.observe(document.body, {subtree: true, childList: true, characterData: true,
                                    attributes: true,
                                    attributeFilter: ["aria-valuenow", "aria-valuetext"]});
    var skip = document.getElementById("pst-skip-link");
    if (skip && targets.length) {
      var link = document.createElement("a");
      link.href = "#" + targets[0].id;
      link.className = "kinlab-skip-to-figure";
      link.textContent = "Skip to the interactive figure";
      link.addEventListener("click", skipToFigure);
      skip.appendChild(link);
    }
  }

  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", setup);
  } else {
    setup();
  }
})();
