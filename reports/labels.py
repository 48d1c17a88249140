"""Names, units and reference numbers shown in the report (no matplotlib, no numpy)."""

# How each sweep axis is drawn: label with unit, log x or not, and tick labels.
AXES = {
    "exposure": {"label": "exposure (gain × default, log scale)", "log": True,
                 "suffix": "×"},
    "color_temperature": {"label": "colour temperature of the lights (K)", "log": False},
    "lamps": {"label": "ceiling lamps (count)", "log": False},
    "lamp_intensity": {"label": "lamp intensity (× default, log scale)", "log": True,
                       "suffix": "×"},
    "sun": {"label": "sunlight with hard shadows", "log": False,
            "categories": {0.0: "off", 1.0: "on"}},
    "sun_intensity": {"label": "sun intensity (× the scene's sun)", "log": False},
    "floor_gloss": {"label": "floor gloss (specular weight, 0 = matte)", "log": False},
    "noise": {"label": "sensor shot noise σ (fraction of full scale)", "log": False},
}
AXIS_TITLES = {
    "exposure": "Exposure", "color_temperature": "Colour temperature",
    "lamps": "Number of ceiling lamps", "lamp_intensity": "Lamp strength",
    "sun": "Sunlight off / on", "sun_intensity": "Sun strength",
    "floor_gloss": "Floor gloss", "noise": "Sensor noise",
}

PAPER_TABLE_I_MS = {  # the paper's Table I: 384x288 on a 2.6 GHz machine
    "preprocess": 8.251, "edges": 1.734, "lines": 9.769, "intersections": 0.928,
    "polygons": 1.965, "homogeneity": 51.221, "merge": 0.193, "total": 75.121}
STAGE_LABELS = {
    "preprocess": "preprocess", "edges": "edge detection",
    "lines": "line segmentation + fitting", "intersections": "intersections",
    "polygons": "polygon generation", "homogeneity": "homogeneity test",
    "merge": "merge", "total": "total"}


def format_value(value, axis):
    """A swept value as its tick label: 0.5×, 5500, off."""
    meta = AXES[axis]
    if "categories" in meta:
        return meta["categories"].get(value, f"{value:g}")
    if "suffix" in meta:  # relative gains on a log axis: two significant digits (0.63×)
        return f"{value:.2g}" + meta["suffix"]
    return f"{value:g}"


def format_values(chosen, all_values, axis):
    """A subset of an axis's values as text: a run of neighbouring values as "a – b", the
    whole axis as "all", else a list."""
    if list(chosen) == list(all_values):
        return "all values"
    runs, run = [], []
    for v in all_values:
        if v in chosen:
            run.append(v)
        elif run:
            runs.append(run)
            run = []
    if run:
        runs.append(run)
    return ", ".join(format_value(r[0], axis) if len(r) == 1 else
                     f"{format_value(r[0], axis)} – {format_value(r[-1], axis)}"
                     for r in runs)
