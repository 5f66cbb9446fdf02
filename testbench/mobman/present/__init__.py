"""Presenting results: the figures (PNG, GIF), the drawing of the frames and the icon, a
command's progress and check results as JUnit XML. Nothing here loads an FMU: each function
draws or writes what it is given."""
