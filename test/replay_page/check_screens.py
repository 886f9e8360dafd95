#!/usr/bin/env python3
"""The replay page's screenshots (browser_test.mjs): the body is drawn and it moves.

usage: check_screens.py BACKGROUND.png T1.png T2.png T1_AGAIN.png
(a) In the view's central region (the middle half of its width, the middle 70 % of its height,
    where the camera frames the astronaut), at least 2 % of the pixels of each time's screenshot
    differ from the background screenshot (the model hidden) by more than 0.1 in a channel (0..1):
    the test body covers about 10 % of the view there, so 2 % fails a scene that is not drawn and
    passes one that is.
(b) The two times differ by more than 0.1 in a channel in at least 0.5 % of the whole view: between
    20 % and 70 % of the test animation the shoulder turns 0.27 rad, the elbow 0.2 rad and the
    payload moves 0.125 m (2 % of the view changed when measured).
(c) The control: T1_AGAIN (the first time set again after the second) changes less than 0.1 % of
    the view against T1, so (b) measures the motion, not noise of the renderer.
"""
import sys

import numpy as np
from matplotlib import image


def load(path):
    return image.imread(path)[:, :, :3].astype(float)


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    background, t1, t2, t1_again = (load(p) for p in sys.argv[1:])
    if not (background.shape == t1.shape == t2.shape):
        sys.exit("FAIL: the screenshots differ in size: %s %s %s" % (background.shape, t1.shape, t2.shape))
    h, w = background.shape[:2]
    centre = (slice(int(0.15 * h), int(0.85 * h)), slice(int(0.25 * w), int(0.75 * w)))
    ok = True
    for name, shot in (("t1", t1), ("t2", t2)):
        drawn = (np.abs(shot[centre] - background[centre]).max(axis=2) > 0.1).mean()
        print("%s: %.1f %% of the central region differs from the background (at least 2 %% needed)" % (name, 100 * drawn))
        ok &= drawn >= 0.02
    moved = (np.abs(t1 - t2).max(axis=2) > 0.1).mean()
    print("t1 -> t2: %.2f %% of the view changed (at least 0.5 %% needed)" % (100 * moved))
    ok &= moved >= 0.005
    noise = (np.abs(t1 - t1_again).max(axis=2) > 0.1).mean()
    print("t1 -> t1 again: %.3f %% of the view changed (less than 0.1 %% allowed)" % (100 * noise))
    ok &= noise < 0.001
    if not ok:
        sys.exit("FAIL: the astronaut is not drawn or does not move")
    print("screenshots: the body is drawn and moves")


if __name__ == "__main__":
    main()
