"""Shared by the plot scripts: reading a run's summary.json and naming runs in legends."""
import json
import os


def summary(outdir):
    try:
        with open(os.path.join(outdir, "summary.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def run_labels(outdirs):
    """Shortest trailing path that tells the runs apart, with l0 and ranks from summary.json."""
    parts = [os.path.normpath(os.path.abspath(d)).split(os.sep) for d in outdirs]
    depth = 1
    while depth < max(len(p) for p in parts) and len({tuple(p[-depth:]) for p in parts}) < len(parts):
        depth += 1
    labels = []
    for d, p in zip(outdirs, parts):
        s = summary(d)
        extra = []
        if "spacing_m" in s:
            extra.append(f"l0 = {s['spacing_m']:g} m")
        if "ranks" in s:
            extra.append(f"{s['ranks']} rank{'s' if s['ranks'] > 1 else ''}")
        labels.append(os.path.join(*p[-depth:]) + (f" ({', '.join(extra)})" if extra else ""))
    return labels


def place_header(fig, title, handles, ncol=3):
    """Title on top, the run legend under it, the panels below both."""
    h = fig.get_figheight()
    lines = title.count("\n") + 1
    rows = (len(handles) + ncol - 1) // ncol
    fig.suptitle(title, y=1 - 0.08 / h, va="top")
    top = 0.12 + 0.25 * lines
    if handles:
        fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, 1 - top / h), ncol=min(ncol, len(handles)),
                   fontsize="small", frameon=False)
    top += 0.22 * rows + 0.1
    fig.tight_layout(rect=(0, 0, 1, 1 - top / h))
