#!/usr/bin/env python3
"""One frame of the replay video is not blank.

usage: check_video_frame.py FRAME.png
The page is 1280 x 720: the 3D view on the left (its background a flat grey-blue), the curves on the
right. In the view's central region, at least 2 % of the pixels must differ from the view's own
background colour (its top-left corner, which the camera leaves empty) by more than 0.1 in a channel
(0..1): the test body covers about 10 % there, and H.264's noise on a flat colour stays near 0.02. And
the curves panel must not be flat either (its pixel values' standard deviation above 0.05).
"""
import sys

import numpy as np
from matplotlib import image


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    frame = image.imread(sys.argv[1])[:, :, :3].astype(float)
    h, w = frame.shape[:2]
    view_w = int(0.6 * w)  # the view is 1280 - 440 px wide: its centre lies well inside 0.6 w
    corner = frame[5:25, 5:25].reshape(-1, 3).mean(axis=0)
    centre = frame[int(0.15 * h):int(0.85 * h), int(0.15 * view_w):int(0.85 * view_w)]
    drawn = (np.abs(centre - corner).max(axis=2) > 0.1).mean()
    curves_std = frame[:, int(0.7 * w):].std()
    print("frame %dx%d: %.1f %% of the view's centre differs from its background %s; curves panel std %.3f"
          % (w, h, 100 * drawn, np.round(corner, 3), curves_std))
    if drawn < 0.02 or curves_std < 0.05:
        sys.exit("FAIL: the video frame is blank")
    print("video frame: not blank")


if __name__ == "__main__":
    main()
