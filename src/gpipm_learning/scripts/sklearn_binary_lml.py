"""Reference values from scikit-learn's binary Laplace GP classifier, for test_sklearn_binary.

Usage: sklearn_binary_lml.py DATA.csv LOG_CONSTANT LOG_LENGTH_SCALE
DATA.csv: one example per line, features then a 0/1 label. Prints two lines, each
"lml d_log_constant d_log_length_scale": sklearn's value as returned, and the value after a second
call warm-started from the converged mode (sklearn's Newton loop stops when Psi improves by < 1e-10
and returns the log-determinant of the previous iterate, so the first value lags the mode slightly).
"""
import sys

import numpy as np
from sklearn.gaussian_process import GaussianProcessClassifier
from sklearn.gaussian_process.kernels import RBF, ConstantKernel


def main():
    data = np.loadtxt(sys.argv[1], delimiter=",", ndmin=2)
    x, y = data[:, :-1], data[:, -1].astype(int)
    theta = np.array([float(sys.argv[2]), float(sys.argv[3])])
    # Free (not "fixed") parameters, so that log_marginal_likelihood accepts theta and returns both
    # gradient components; optimizer=None keeps fit() from changing them.
    kernel = ConstantKernel(np.exp(theta[0]), (1e-10, 1e10)) * RBF(np.exp(theta[1]), (1e-10, 1e10))
    for warm in (False, True):
        gpc = GaussianProcessClassifier(kernel=kernel, optimizer=None, warm_start=warm, max_iter_predict=1000)
        gpc.fit(x, y)
        lml, grad = gpc.log_marginal_likelihood(theta, eval_gradient=True)
        if warm:  # again from the converged mode cached by the previous call
            lml, grad = gpc.log_marginal_likelihood(theta, eval_gradient=True)
        print("%.15g %.15g %.15g" % (lml, grad[0], grad[1]))


if __name__ == "__main__":
    main()
