#!/usr/bin/python3
"""Writes the fit benchmark's data set: scikit-learn's 8x8 digits (../shared/data/classification/digits.csv.gz)
upsampled to 16x16 = 256 features by bilinear interpolation, split into a stratified training set of
TRAIN_PER_CLASS x 10 rows and a test set of the rest.

usage: digits256.py DIGITS_CSV_GZ OUT_DIR [--train-per-class 50] [--seed 1]
Writes OUT_DIR/train.csv and OUT_DIR/test.csv: a header f0..f255,label and one row per image.
"""

import argparse
import gzip
import os
import sys

import numpy as np
from scipy.ndimage import zoom


def read_digits(path):
    with gzip.open(path, "rt") as f:
        lines = [line.strip() for line in f if line.strip()]
    # Rows of 64 pixels and the label; scikit-learn's bundled copy starts with a line "n,d,names...".
    first = lines[0].split(",")
    body = lines if len(first) == 65 else lines[1:]
    table = np.array([[float(v) for v in line.split(",")] for line in body])
    return table[:, :-1], table[:, -1].astype(int)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("digits")
    parser.add_argument("out_dir")
    parser.add_argument("--train-per-class", type=int, default=50)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()

    x, y = read_digits(args.digits)
    if x.shape[1] != 64:
        sys.exit("digits256.py: %s has %d features per row, expected 64 (8x8 images)" % (args.digits, x.shape[1]))
    images = x.reshape(-1, 8, 8)
    upsampled = np.stack([zoom(img, 2.0, order=1) for img in images]).reshape(len(images), 256)

    rng = np.random.default_rng(args.seed)
    train_rows = []
    for c in np.unique(y):
        rows = np.flatnonzero(y == c)
        if len(rows) <= args.train_per_class:
            sys.exit("digits256.py: class %d has only %d rows" % (c, len(rows)))
        train_rows.extend(rng.choice(rows, args.train_per_class, replace=False))
    train_rows = np.sort(np.array(train_rows))
    test_rows = np.setdiff1d(np.arange(len(y)), train_rows)

    os.makedirs(args.out_dir, exist_ok=True)
    header = ",".join("f%d" % j for j in range(256)) + ",label"
    for name, rows in (("train", train_rows), ("test", test_rows)):
        path = os.path.join(args.out_dir, name + ".csv")
        with open(path, "w") as f:
            f.write(header + "\n")
            for i in rows:
                f.write(",".join("%.6g" % v for v in upsampled[i]) + ",%d\n" % y[i])
        print("wrote %s: %d rows x 256 features" % (path, len(rows)), file=sys.stderr)


if __name__ == "__main__":
    main()
