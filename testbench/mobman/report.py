"""``mobman report``: one self-contained HTML page of the paper's scenario: every figure, the
tables of ``demo``, ``poles`` and ``sensitivity``, and the checks of spec §5, each marked passed
or failed beside the figure that shows it; then the car-like platform's loop with the checks of
spec §8.

Images are embedded (data URIs), so the page can be mailed or archived alone; a script on the
page counts the images that loaded (a test opens it in headless Chromium and reads the count).
"""

import base64
import html
from pathlib import Path

import numpy as np

from mobman.poles import design_response, pair_gap, stable


class Check:
    """One spec §5 check: what it asks, whether it holds, the measured figure, the image."""

    def __init__(self, name, passed, detail, figure=None):
        self.name, self.passed, self.detail, self.figure = name, bool(passed), detail, figure


def error_checks(exact, with_errors, figure, prefix=""):
    """Error dynamics (exact parameters: within 1e-4 m of the design, ``|e(8 s)| <= 1e-8 m``) and
    convergence with the 3-5 % set (``|e(8 s)| <= 1e-5 m``); ``prefix`` starts each name."""
    e = exact.errors()
    t = exact.time
    h = t[1] - t[0]
    rates = np.gradient(e, h, axis=0)
    gap = max(float(np.abs(e[:, i] - design_response(t, e[0, i], rates[0, i])).max()) for i in range(4))
    end = float(np.abs(e[-1]).max())
    end_err = float(np.abs(with_errors.errors()[-1]).max())
    after = with_errors.time >= 1.5
    worst = float(np.abs(with_errors.errors()[after]).max())
    return [
        Check(
            prefix + "error dynamics, exact parameters: every axis within 1e-4 m of the designed response",
            gap <= 1e-4,
            f"largest gap {gap:.2e} m",
            figure,
        ),
        Check(
            prefix + "exact parameters: |e(8 s)| <= 1e-8 m", end <= 1e-8, f"|e(8 s)| = {end:.2e} m", figure
        ),
        Check(
            prefix + "3-5 % parameter errors: the errors converge, |e(8 s)| <= 1e-5 m",
            end_err <= 1e-5,
            f"|e(8 s)| = {end_err:.2e} m; largest error after 1.5 s {worst * 1e3:.3f} mm",
        ),
    ]


def pole_checks(exact_report, error_report, figures, prefix=""):
    """Measured poles within 1 % of the design's -6 (exact), in the left half-plane (3-5 %)."""
    target = exact_report["target"]
    pairs = [pair for lin in exact_report["linearized"] for pair in lin["axes"]] + list(
        exact_report["identified"]
    )
    gap = max(pair_gap(pair, target) for pair in pairs)
    worst = max(max(lin["poles"].real) for lin in error_report["linearized"])
    worst_identified = float(np.max(np.real(error_report["identified"])))
    return [
        Check(
            prefix
            + "poles measured from the FMUs (linearized and identified) within 1 % of the design, exact parameters",
            gap <= 0.01,
            f"largest gap of a pair's characteristic polynomial {gap:.2%}",
            figures[0],
        ),
        Check(
            prefix + "poles with the 3-5 % set in the left half-plane",
            stable(error_report),
            f"largest real part {worst:+.3f} 1/s linearized, {worst_identified:+.3f} 1/s identified from e(t)",
            figures[1],
        ),
    ]


def invariant_checks(exact, with_errors, figure):
    """The nonholonomic constraint ``|A(q) q_dot| <= 1e-12 m/s`` throughout both runs."""
    worst = max(float(np.abs(r["plant.constraint_residual"]).max()) for r in (exact, with_errors))
    return [Check("|A(q) q_dot| <= 1e-12 m/s throughout", worst <= 1e-12, f"largest {worst:.1e} m/s", figure)]


def car_checks(exact, with_errors, figures):
    """spec §8's figures of the car-like loop besides its error and pole checks: F's error
    below 2e-5 m from 2 s on (exact), the steering angle passing -90 deg near the cusp with
    ``det J`` away from 0, and both constraint rows within 1e-12 m/s in both runs."""
    t = exact.time
    e_f = float(np.abs(exact.base_errors())[t >= 2.0].max())
    e_f_err = float(np.abs(with_errors.base_errors()[-1]).max())
    gamma = exact["plant.gamma"]
    crossings = t[np.nonzero(np.diff(np.sign(gamma + np.pi / 2)))[0]]
    cusp = t[np.nonzero(np.abs(np.diff(exact["trajectory.gamma_d"])) > 1.0)[0]]
    near = len(crossings) == 1 and len(cusp) == 1 and abs(crossings[0] - cusp[0]) <= 0.5
    det = float(np.abs(exact["controller.det_J"]).min())
    residual = max(float(np.abs(r["plant.constraint_residual"]).max()) for r in (exact, with_errors))
    where = (
        f"-90 deg at t = {crossings[0]:.2f} s, cusp at {cusp[0]:.2f} s" if near else f"crossings {crossings}"
    )
    return [
        Check(
            "car-like: F's error (internal dynamics) below 2e-5 m from 2 s on, exact parameters",
            e_f <= 2e-5,
            f"largest {e_f:.2e} m; left at rest with the 3-5 % set: {e_f_err:.2e} m (reported)",
            figures[0],
        ),
        Check(
            "car-like: the steering angle passes -90 deg near the cusp, det J away from 0",
            near and det > 0.0,
            f"{where}; smallest |det J| {det:.2e} m4",
            figures[1],
        ),
        Check(
            "car-like: both constraint rows |A(q) q_dot| <= 1e-12 m/s throughout",
            residual <= 1e-12,
            f"largest {residual:.1e} m/s",
        ),
    ]


def exact_pole_checks(rest_gap, along, prefix=""):
    """The exact linearization (directional derivatives): at rest the characteristic polynomial
    is the design's to 1e-8; along the motion each axis' pair has its mean at -6 to 1e-6."""
    worst = max(abs(mean + 6.0) for _, means in along for mean in means)
    times = ", ".join(f"{t:g}" for t, _ in along)
    return [
        Check(
            prefix + "exact linearization at rest: the designed characteristic polynomial",
            rest_gap <= 1e-8,
            f"largest relative gap of a coefficient {rest_gap:.1e}",
        ),
        Check(
            prefix + "exact linearization along the motion: every axis' pole pair at -6",
            worst <= 1e-6,
            f"largest gap of a pair's mean {worst:.1e} 1/s at t = {times} s",
        ),
    ]


def _image(path):
    data = base64.b64encode(Path(path).read_bytes()).decode()
    kind = "gif" if str(path).endswith(".gif") else "png"
    return f'<img src="data:image/{kind};base64,{data}" alt="{html.escape(Path(path).name)}">'


_STYLE = (
    "body{font-family:sans-serif;max-width:70em;margin:2em auto;color:#222}"
    "img{max-width:100%;border:1px solid #ddd;margin:0.5em 0}"
    "pre{background:#f6f6f6;padding:0.8em;overflow-x:auto;font-size:0.85em}"
    "table{border-collapse:collapse}td,th{padding:3px 10px;border-bottom:1px solid #ddd;text-align:left}"
    ".passed{color:#17752b;font-weight:bold}.failed{color:#b00020;font-weight:bold}"
)

# Counts the images that loaded (naturalWidth > 0) once the page is loaded.
_SCRIPT = (
    "window.addEventListener('load',function(){var im=document.images,n=0;"
    "for(var i=0;i<im.length;i++){if(im[i].complete&&im[i].naturalWidth>0){n++;}}"
    "document.getElementById('images-loaded').textContent='images loaded: '+n+' of '+im.length;});"
)


def write(path, checks, sections):
    """The page: the checks first (passed/failed, figure), then each ``(title, text, images)``
    section. Returns the path."""
    passed = sum(c.passed for c in checks)
    rows = "".join(
        f'<tr><td class="{"passed" if c.passed else "failed"}">{"passed" if c.passed else "FAILED"}</td>'
        f"<td>{html.escape(c.name)}</td><td>{html.escape(c.detail)}</td></tr>"
        for c in checks
    )
    shown = []
    body = [
        '<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><title>mobman report</title>',
        f"<style>{_STYLE}</style><script>{_SCRIPT}</script></head><body>",
        "<h1>mobman: the paper's scenario through the FMUs</h1>",
        f"<p>Checks of the specification (docs/specification.md, §5 and §8): {passed} of {len(checks)} passed.</p>",
        f"<table><tr><th></th><th>check</th><th>measured</th></tr>{rows}</table>",
    ]
    for c in checks:
        if c.figure and c.figure not in shown:
            shown.append(c.figure)
            body.append(f"<h3>{html.escape(c.name)}</h3>{_image(c.figure)}")
    for title, text, images in sections:
        body.append(f"<h2>{html.escape(title)}</h2>")
        if text:
            body.append(f"<pre>{html.escape(text)}</pre>")
        body += [_image(i) for i in images if i not in shown]
    body.append('<p id="images-loaded">images loaded: (script did not run)</p></body></html>')
    Path(path).write_text("\n".join(body) + "\n")
    return Path(path)
