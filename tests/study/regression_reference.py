#!/usr/bin/env python3
"""Reference fits for tests/study/logistic_test.cpp and linear_fit_test.cpp: the same fixed data
fitted by statsmodels (maximum-likelihood logit, OLS with HC3) and, for Firth's penalised
likelihood, which statsmodels lacks, by scipy's optimiser on the penalised log-likelihood written
out here from its definition. Reads a CSV (columns x1,
x2, y, z), prints JSON. Needs Debian's python3-statsmodels."""
import json
import sys

import numpy as np
import pandas as pd
import statsmodels.api as sm
from scipy.optimize import brentq, minimize

CHI2_95 = 3.841458820694124


def penalised(beta, X, y):
    eta = X @ beta
    p = 1 / (1 + np.exp(-eta))
    w = p * (1 - p)
    sign, logdet = np.linalg.slogdet(X.T @ (X * w[:, None]))
    return np.sum(y * eta - np.logaddexp(0, eta)) + 0.5 * logdet


def firth(X, y, start, fixed=None):
    free = [j for j in range(X.shape[1]) if fixed is None or j != fixed[0]]

    def full(b):
        beta = np.empty(X.shape[1])
        beta[free] = b
        if fixed is not None:
            beta[fixed[0]] = fixed[1]
        return beta

    r = minimize(lambda b: -penalised(full(b), X, y), start[free], method="BFGS", options={"gtol": 1e-10, "maxiter": 10000})
    return full(r.x), -r.fun


def profile_bounds(X, y, beta, lmax, j):
    def deviance(v):
        return 2 * (lmax - firth(X, y, beta, (j, v))[1]) - CHI2_95
    return [brentq(deviance, beta[j] - 20, beta[j], xtol=1e-10), brentq(deviance, beta[j], beta[j] + 20, xtol=1e-10)]


def main(path):
    d = pd.read_csv(path)
    X = sm.add_constant(d[["x1", "x2"]].to_numpy())
    y = d["y"].to_numpy(dtype=float)
    logit = sm.Logit(y, X).fit(disp=0, tol=1e-12, maxiter=200)
    beta, lmax = firth(X, y, logit.params)
    ols = sm.OLS(d["z"].to_numpy(dtype=float), X).fit(cov_type="HC3")
    out = {
        "logit": {"params": list(logit.params), "bse": list(logit.bse), "llf": logit.llf},
        "firth": {"params": list(beta), "llf": lmax, "profile_x1": profile_bounds(X, y, beta, lmax, 1)},
        "ols_hc3": {"params": list(ols.params), "bse": list(ols.bse), "ci95": ols.conf_int(0.05).tolist()},
    }
    print(json.dumps(out))


if __name__ == "__main__":
    main(sys.argv[1])
