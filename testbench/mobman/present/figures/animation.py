"""The animation of a run (GIF): the robot along its planned and simulated paths."""

import numpy as np

from mobman.core.docstrings import parameters
from mobman.present.figures.common import IMAGE, RESULT
from mobman.present.figures.paper import _draw_pose, simulated_pose

#: The animations' size: ``ANIMATION_PIXELS`` square at ``ANIMATION_DPI``.
ANIMATION_PIXELS, ANIMATION_DPI = 840, 120


@parameters(RESULT, IMAGE)
def animate(result, plan_p, geometry, path, fps=10, every=0.1):
    """A GIF of the simulated robot (a closed-loop result, either platform) over its plan:
    one frame every ``every`` s of simulated time, played at ``fps`` frames per second.

    Parameters
    ----------
    plan_p : dict
        Its :func:`plan`.
    geometry : dict
    fps : int
    every : float
        Simulated seconds per frame.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from PIL import Image

    platform = 2 if getattr(result, "platform", "diff") == "car" else 1
    # An Agg canvas of its own (whatever pyplot's backend), at the GIF's resolution: each frame
    # is the canvas's pixels as drawn.
    size = ANIMATION_PIXELS / ANIMATION_DPI
    fig = Figure(figsize=(size, size), dpi=ANIMATION_DPI)
    FigureCanvasAgg(fig)
    ax = fig.subplots()
    h = result.time[1] - result.time[0]
    stride = max(1, round(every / h))
    frames = list(range(0, len(result.time), stride))
    pad = 0.6
    xs = np.concatenate([plan_p["x_E_d"], plan_p["x_F_d"]])
    ys = np.concatenate([plan_p["y_E_d"], plan_p["y_F_d"]])
    limits = (xs.min() - pad, xs.max() + pad, ys.min() - pad, ys.max() + pad)
    # What every frame shares is drawn once (the plan, the axes, the grid); each frame restores
    # that picture and draws over it only what moves: the trail, the robot and the title's
    # time. Redrawing the whole figure for each frame took three times as long, most of it
    # laying out the same axes again.
    ax.plot(plan_p["x_E_d"], plan_p["y_E_d"], color="C0", lw=0.8)
    ax.plot(plan_p["x_F_d"], plan_p["y_F_d"], "--", color="C1", lw=0.8)
    ax.set(xlim=limits[:2], ylim=limits[2:], xlabel="x (m)", ylabel="y (m)")
    ax.set_aspect("equal")
    ax.grid(True, alpha=0.3)
    title = ax.set_title(" ", fontsize=10)
    (trail,) = ax.plot([], [], color="C3", lw=1.2)
    fig.canvas.draw()
    background = fig.canvas.copy_from_bbox(fig.bbox)
    images = []
    for k in frames:
        fig.canvas.restore_region(background)
        trail.set_data(result["plant.x_E"][: k + 1], result["plant.y_E"][: k + 1])
        before = len(ax.lines)
        _draw_pose(ax, simulated_pose(result, k), platform, geometry, alpha=1.0)
        robot = ax.lines[before:]
        title.set_text(f"simulated robot, t = {result.time[k]:.1f} s")
        for artist in (trail, *robot, title):
            ax.draw_artist(artist)
        images.append(
            Image.frombuffer("RGBA", fig.canvas.get_width_height(), fig.canvas.buffer_rgba()).convert("RGB")
        )
        for artist in robot:
            artist.remove()
    # One palette for the whole GIF, chosen from the first frame as Pillow chooses one for each
    # frame (every frame has the same colours): mapping each frame onto it is a tenth of the
    # time of choosing a palette per frame.
    palette = images[0].quantize(colors=256, method=Image.Quantize.FASTOCTREE)
    # Its entry nearest white made white, the background's colour (octree's is 254 grey).
    entries = np.array(palette.getpalette(), dtype=int).reshape(-1, 3)
    entries[np.abs(entries - 255).sum(axis=1).argmin()] = 255
    palette.putpalette(entries.ravel().tolist())
    frames_p = [im.quantize(palette=palette, dither=Image.Dither.NONE) for im in images]
    frames_p[0].save(path, save_all=True, append_images=frames_p[1:], duration=round(1000 / fps), loop=0)
    return path
