"""The Cognitive TransFuser paper's published numbers (docs/design.md §1), for comparison only.

These are CARLA results from the paper's Table 1; cogtf-bench runs on SUMO stand-in towns, so
they are a reference for the *shape* of the study (which variant wins, by how much), not values
to match digit for digit.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class PaperRow:
    """One row of the paper's Table 1; ``None`` where the paper reports nothing."""

    label: str
    short_ds: float | None
    short_rc: float | None
    long_ds: float | None
    long_rc: float | None
    red_lights: str | None = None  # as printed: "1.7 (0.022)", ">8 (>0.102)"
    inference: str | None = None  # as printed: "22.6 (+6.1) [44.2]"


# Reference methods first, then TransFuser, its variants and "ours", as in the paper.
PAPER_ROWS: tuple[PaperRow, ...] = (
    PaperRow("CILRS", 7.47, 13.40, 3.68, 7.19),
    PaperRow("LBC", 30.97, 55.01, 7.05, 32.09),
    PaperRow("NEAT", 58.70, 77.32, 37.72, 62.13),
    PaperRow("Roach", 65.26, 88.24, 43.64, 80.37),
    PaperRow("WOR", 64.79, 87.47, 44.80, 42.41),
    PaperRow("TransFuser (baseline)", 54.52, 78.41, 33.15, 56.36, ">8 (>0.102)", "16.5"),
    PaperRow("Early fusion (TL)", 70.76, 78.81, 35.38, 77.70, "1.7 (0.022)"),
    PaperRow("Late fusion (TL)", 54.32, 66.73, 32.59, 72.62, "1.3 (0.019)"),
    PaperRow("Early fusion (SS)", 69.45, 87.46, 40.87, 89.63, None, "22.6 (+6.1) [44.2]"),
    PaperRow("All fusion (SS)", 56.79, 67.85, 48.87, 87.15, None, "27.4 (+10.9) [36.5]"),
    PaperRow("Aux. head (TL)", 79.34, 90.82, 53.21, 95.76, "1.7 (0.019)", "16.5 [60.6]"),
    PaperRow("Aux. head (SS)", 63.37, 73.09, 45.15, 86.43, ">8 (>0.102)", "16.5 [60.6]"),
    PaperRow("Aux. head (TL & SS)", 78.87, 89.12, 50.12, 96.17, "1.7 (0.019)", "16.5 [60.6]"),
    PaperRow(
        "Ours: Early fusion (SS) + Aux. head (TL)",
        80.67,
        95.14,
        52.70,
        96.18,
        "1.7 (0.019)",
        "22.6 (+6.1) [44.2]",
    ),
)

# The auxiliary networks the paper pre-trained (docs/design.md §1), shown beside ours.
PAPER_AUX = {
    "ss": "STDC-Seg50: 71.9 mIoU on Cityscapes at 250 FPS (GTX 1080Ti)",
    "tl": "YOLOv3: mAP 0.919 on LISA (six TL classes, 426×426 input)",
}
