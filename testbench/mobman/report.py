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

from mobman.analysis.design import PLATFORM_AXES, design_response
from mobman.analysis.poles import pair_gap, stable
from mobman.core.docstrings import parameters
from mobman.core.outcome import Outcome

#: The two runs the checks judge.
RUNS = """\
exact : mobman.scenario.result.Result
    The run with exact estimates.
with_errors : mobman.scenario.result.Result
    The run with the 3-5 % set.
"""


class Check:
    """One spec §5 check: what it asks, whether it holds, the measured figure, the image.

    Parameters
    ----------
    name : str
        What the check asks.
    passed : bool
        Whether it holds.
    detail : str
        The measured figure, in words.
    figure : str, optional
        The image that shows it.
    """

    def __init__(self, name, passed, detail, figure=None):
        self.name, self.passed, self.detail, self.figure = name, bool(passed), detail, figure


@parameters(RUNS)
def error_checks(exact, with_errors, figure, prefix=""):
    """Error dynamics (exact parameters: within 1e-4 m of the design, ``|e(8 s)| <= 1e-8 m``) and
    convergence with the 3-5 % set (``|e(8 s)| <= 1e-5 m``); ``prefix`` starts each name.

    Parameters
    ----------
    figure : str
        The image the checks show.
    prefix : str

    Returns
    -------
    list of Check
    """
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
    """Measured poles within 1 % of the design's -6 (exact), in the left half-plane (3-5 %).

    Parameters
    ----------
    exact_report, error_report : dict
        :func:`mobman.analysis.poles.pole_report` of both runs.
    figures : dict
        The images by name.
    prefix : str

    Returns
    -------
    list of Check
    """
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


@parameters(RUNS)
def invariant_checks(exact, with_errors, figure):
    """The nonholonomic constraint ``|A(q) q_dot| <= 1e-12 m/s`` throughout both runs.

    Parameters
    ----------
    figure : str

    Returns
    -------
    list of Check
    """
    worst = max(float(np.abs(r["plant.constraint_residual"]).max()) for r in (exact, with_errors))
    return [Check("|A(q) q_dot| <= 1e-12 m/s throughout", worst <= 1e-12, f"largest {worst:.1e} m/s", figure)]


@parameters(RUNS)
def car_checks(exact, with_errors, figures):
    """spec §8's figures of the car-like loop besides its error and pole checks: F's error
    below 2e-5 m from 2 s on (exact), the steering angle passing -90 deg near the cusp with
    ``det J`` away from 0, and both constraint rows within 1e-12 m/s in both runs.

    Parameters
    ----------
    figures : dict
        The images by name.

    Returns
    -------
    list of Check
    """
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
    is the design's to 1e-8; along the motion each axis' pair has its mean at -6 to 1e-6.

    Parameters
    ----------
    rest_gap : float
        The largest relative gap of the characteristic polynomial at rest.
    along : list of dict
        The axis pairs along the motion (:func:`mobman.analysis.transition.axis_poles`).
    prefix : str

    Returns
    -------
    list of Check
    """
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
    section. Returns the path.

    Parameters
    ----------
    path : pathlib.Path
        The HTML page.
    checks : list of Check
    sections : list of (str, str, list)
    """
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


def _no_stage(_what):
    """A stage callback that shows nothing."""


def build(setup, out, stop=8.0, jobs=2, stage=_no_stage, robustness=()):
    """Runs everything the page shows and writes ``out/report.html``.

    Parameters
    ----------
    setup : mobman.scenario.runs.Setup
        The FMUs, step and settings (both platforms are run).
    out : path-like
        The folder of the page and its figures.
    stop : float
        Stop time of the scenario runs (s).
    jobs : int
        Workers of the sensitivity study.
    stage : callable
        ``stage(what)`` is called as each stage starts (progress).
    robustness : sequence of dict
        Robustness studies to show (:func:`mobman.studies.robustness.study.study` results, as their JSON
        files give them back); none: the page says how to make them.

    Returns
    -------
    tuple
        ``(page, checks, tables)``: the page's path, its :class:`Check` list, and the summary
        tables of both platforms (text).
    """
    from mobman.analysis import poles
    from mobman.present import figures
    from mobman.scenario.runs import animation, run_case, summary_header
    from mobman.studies import sensitivity

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    setup = setup.on("diff")
    rows, made, results = [], [], {}
    for param_error in (False, True):
        stage(f"the paper's scenario, {_case(param_error)}")
        line, files, results[param_error] = run_case(setup, param_error, stop, out)
        rows.append(line)
        made += files
    exact, with_errors = results[False], results[True]
    table = "\n".join([summary_header("diff"), *rows])
    stage("the animation and the error and constraint figures")
    gif = animation(setup, exact, out)
    error_fig = figures.fig_error_vs_design(
        exact, out / "error_vs_design.png", PLATFORM_AXES["diff"], design_response
    )
    residual_fig = figures.fig_constraint(exact, with_errors, out / "constraint_residual.png")
    reports, pole_figs = {}, []
    for param_error in (False, True):
        stage(f"the measured poles, {_case(param_error)}")
        reports[param_error] = poles.pole_report(setup.loop(param_error), result=results[param_error])
        name = "poles_param_error" if param_error else "poles"
        title = (
            f"Closed-loop error poles, {'with 3-5 % parameter errors' if param_error else 'exact parameters'}"
        )
        pole_figs.append(figures.pole_zero(reports[param_error], out / f"{name}.png", title))
    stage(f"the sensitivity study ({jobs} worker(s))")
    study = sensitivity.study(samples=8, seed=1, jobs=jobs, step=setup.step, fmus=setup.fmus, progress=None)
    bad = sensitivity.compare(study, sensitivity.load_baseline())
    car_checks, car_sections, car_table = _car_part(setup.on("car"), out, stop, stage)
    robust_checks, robust_sections = _robustness_part(setup, robustness, out, stage)
    checks = [
        *error_checks(exact, with_errors, error_fig),
        *pole_checks(reports[False], reports[True], pole_figs),
        *invariant_checks(exact, with_errors, residual_fig),
        Check(
            "sensitivity figures within the regression baseline's bands",
            not bad,
            f"{len(bad)} figure(s) out of band" if bad else "all within 1e-3 relative, 1e-9 m",
        ),
        *car_checks,
        *robust_checks,
    ]
    page = write(
        out / "report.html",
        checks,
        [
            ("The paper's scenario (demo)", table, [m for m in made if str(m).endswith(".png")]),
            ("The closed loop following the crack", "", [gif]),
            ("Poles, exact parameters", poles.format_report(reports[False]), []),
            ("Poles, 3-5 % parameter errors", poles.format_report(reports[True]), []),
            ("Sensitivity (8 Monte Carlo samples, seed 1)", sensitivity.format_study(study), []),
            *car_sections,
            *robust_sections,
        ],
    )
    return page, checks, (table, car_table)


def _robustness_part(setup, studies, out, stage):
    """The robustness studies' checks and sections: the worst case against the specification,
    the worst-case trajectories beside the paper's set and the Monte Carlo envelope, the margin
    and the frozen-time eigenvalues."""
    from mobman.studies import robustness

    if not studies:
        how = (
            "Not in this report: `mobman robustness` (and `mobman robustness --platform car`) write "
            "out/robustness/robustness.json (car_robustness.json), which `mobman report` then shows."
        )
        return [], [("Robustness: the worst case over the estimates' error box", how, [])]
    checks, sections = [], []
    for result in studies:
        platform = result["platform"]
        stage(f"the robustness study's worst cases ({platform})")
        image = robustness.plot(result, out, setup.fmus, setup.step)
        for case in robustness.checks(result):
            checks.append(
                Check(
                    f"robustness ({platform}): {case.name}",
                    case.failure is None,
                    case.failure or "kept",
                    image,
                )
            )
        title = f"Robustness ({platform}): the worst case over ±{100 * result['box']:g} %, the margin, frozen-time poles"
        sections.append((title, robustness.format_study(result), [image]))
    return checks, sections


def _case(param_error):
    return "3-5 % parameter errors" if param_error else "exact parameters"


def _car_part(setup, out, stop, stage):
    """The car-like loop's part of the page (spec §8): its checks, sections and table."""
    from mobman.analysis import poles
    from mobman.analysis.exact import exact_report
    from mobman.analysis.transition import axis_poles
    from mobman.present import figures
    from mobman.scenario.runs import animation, run_case, summary_header

    rows, made, results, reports, pole_figs = [], [], {}, {}, []
    for case in (False, True):
        stage(f"the car-like loop, {_case(case)}")
        line, files, results[case] = run_case(setup, case, stop, out)
        rows.append(line)
        made += files
    for case in (False, True):
        stage(f"the car-like loop's measured poles, {_case(case)}")
        reports[case] = poles.pole_report(setup.loop(case), result=results[case])
        name, what = ("car_poles_param_error", "3-5 % parameter errors") if case else ("car_poles", "exact")
        pole_figs.append(
            figures.pole_zero(reports[case], out / f"{name}.png", f"Car-like loop: error poles, {what}")
        )
    stage("the car-like loop's figures and animation")
    error_fig = figures.fig_error_vs_design(
        results[False], out / "car_error_vs_design.png", PLATFORM_AXES["car"], design_response
    )
    gif = animation(setup, results[False], out)
    stage("the car-like loop's exact linearization")
    linear = exact_report(setup.fmus, "car")
    along = [(t0, [mean for _, mean in axis_poles(cont, linear["delta"])]) for t0, cont, _ in linear["along"]]
    checks = [
        *error_checks(results[False], results[True], error_fig, prefix="car-like: "),
        *pole_checks(reports[False], reports[True], pole_figs, prefix="car-like: "),
        *exact_pole_checks(linear["gap"], along, prefix="car-like: "),
        *car_checks(results[False], results[True], [out / "car_errors.png", out / "car_steering.png"]),
    ]
    table = "\n".join([summary_header("car"), *rows])
    sections = [
        (
            "The car-like platform (spec §8): look-ahead control of [E, P]",
            table,
            [m for m in made if str(m).endswith(".png")],
        ),
        ("The car-like loop following the crack", "", [gif]),
        ("Car-like poles, exact parameters", poles.format_report(reports[False]), []),
        ("Car-like poles, 3-5 % parameter errors", poles.format_report(reports[True]), []),
    ]
    return checks, sections, table


#: Where ``mobman robustness`` writes its results by default (what the report shows).
ROBUSTNESS_FILES = ("out/robustness/robustness.json", "out/robustness/car_robustness.json")


def command(setup, out, stop=8.0, jobs=2, robustness=None):
    """What ``mobman report`` does: :func:`build` with a progress line per stage, the tables
    and every check as text; fails when a check fails.

    Parameters
    ----------
    setup, out, stop, jobs
        As for :func:`build`.
    robustness : list of path-like, optional
        ``mobman robustness`` JSON files to show (default: those of :data:`ROBUSTNESS_FILES`
        that exist).

    Returns
    -------
    mobman.core.outcome.Outcome
    """
    import json

    from mobman.present.progress import Stages

    files = robustness or [f for f in ROBUSTNESS_FILES if Path(f).exists()]
    studies = [json.loads(Path(f).read_text()) for f in files]
    stage = Stages("report", 12 + len(studies))
    try:
        page, checks, tables = build(setup, out, stop, jobs, stage, studies)
    finally:
        stage.close()
    lines = [*tables, *(f"{'passed' if c.passed else 'FAILED'}: {c.name} ({c.detail})" for c in checks)]
    return Outcome({}, "\n".join(lines), [page], failed=not all(c.passed for c in checks))
