"""The robustness margin ``rho``: the largest radius of the box whose worst case keeps the
specification (the errors converge, ``|e(8 s)| <= end_error``, and the largest error after
1.5 s is within ``max_error``), to ``tolerance``; what breaks it just above is reported with
the criterion it breaks.
"""

from mobman.studies.robustness.search import END_ERROR, MAX_ERROR, _json_number, search, violation


def _scaled(errors, radius):
    """``errors`` stretched so that the largest is ``radius``."""
    top = max(abs(v) for v in errors.values())
    return {k: v * radius / top for k, v in errors.items()}


def margin(
    evaluator, names, max_error=MAX_ERROR, end_error=END_ERROR, tolerance=1e-3, start=0.05, cap=0.5, starts=3
):
    """The largest radius ``rho`` whose worst case keeps the specification, to ``tolerance``.

    A radius *holds* when the worst-case search (:func:`search` of :func:`violation`'s score)
    finds no point breaking the specification; it is *broken* by any point that does. From the
    first radius searched (``start``) the breaking point's direction is followed outwards
    (``start`` times 1.25, 1.25**2, ... up to ``cap``) and then bisected to ``tolerance``
    (single runs); the radius ``tolerance`` below the break is searched in full: if it holds
    it is ``rho``, else its breaking point gives a new direction and the same is done again.

    Parameters
    ----------
    evaluator : Evaluator
    names : sequence of str
        The estimates that vary.
    max_error, end_error : float
        The specification's bounds (m).
    tolerance : float
        The width of the final bracket (relative error: 1e-3 is 0.1 %).
    start : float
        The first radius searched.
    cap : float
        The largest radius tried; ``rho`` is reported as ``cap`` when nothing breaks there.
    starts : int
        Worst vertices that start each local search.

    Returns
    -------
    dict
        ``rho``, ``max_error``, ``end_error``, ``tolerance``, ``broken_by`` (``errors``,
        ``criterion``, ``radius``, ``figures``; None when nothing broke up to ``cap``) and
        ``searches`` (each full search: ``radius``, ``holds``, ``score``).
    """

    def score(record):
        return violation(record, max_error, end_error)[0]

    def breaks(errors):
        return score(evaluator.run([errors])[0]) > 1.0

    searches, lo, hi, direction, witness, radius = [], 0.0, None, None, None, start
    while True:
        found = search(evaluator, names, radius, score, starts)
        holds = found["value"] <= 1.0
        searches.append({"radius": radius, "holds": bool(holds), "score": _json_number(found["value"])})
        if holds and hi is not None:
            # The radius a tolerance below a break holds: the bracket is as narrow as asked.
            return _margin_result(radius, witness, evaluator, max_error, end_error, tolerance, searches)
        below = lo
        if not holds:
            hi, direction, witness = radius, found["errors"], found["errors"]
        else:
            lo = below = radius
            # Outwards along the worst point's direction until something breaks.
            t = radius
            while hi is None and t < cap:
                t = min(cap, t * 1.25)
                if breaks(_scaled(found["errors"], t)):
                    hi, direction, witness = t, found["errors"], _scaled(found["errors"], t)
                else:
                    below = t
            if hi is None:
                if radius >= cap:
                    return _margin_result(cap, None, evaluator, max_error, end_error, tolerance, searches)
                radius = cap
                continue
        # The break along the direction, bisected to half the tolerance.
        while hi - below > tolerance / 2:
            mid = (hi + below) / 2
            if breaks(_scaled(direction, mid)):
                hi, witness = mid, _scaled(direction, mid)
            else:
                below = mid
        if hi - lo <= tolerance:
            return _margin_result(lo, witness, evaluator, max_error, end_error, tolerance, searches)
        radius = hi - tolerance


def _margin_result(rho, breaking, evaluator, max_error, end_error, tolerance, searches):
    broken = None
    if breaking is not None:
        record = evaluator.run([breaking])[0]
        broken = {
            "errors": evaluator.full(breaking),
            "criterion": violation(record, max_error, end_error)[1],
            "radius": max(abs(v) for v in breaking.values()),
            "figures": record.get("figures"),
        }
    return {
        "rho": rho,
        "max_error": max_error,
        "end_error": end_error,
        "tolerance": tolerance,
        "broken_by": broken,
        "searches": searches,
    }
