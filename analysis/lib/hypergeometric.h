// Gauss hypergeometric function 2F1(a, b; c; -x) for x >= 0, as needed by eq. (sk-exp).
#pragma once

namespace cohesive_disk {

// 1 / Gamma(x), zero at the poles x = 0, -1, -2, ...
double reciprocal_gamma(double x);

// Power series sum_n (a)_n (b)_n / ((c)_n n!) z^n, |z| < 1.
double hyp2f1_series(double a, double b, double c, double z);

// 2F1(a, b; c; -x), x >= 0: the Pfaff transformation (1+x)^-a 2F1(a, c-b; c; x/(1+x)) for
// x <= 3, and for larger x the 1/z connection formula (needs a - b not an integer), which is
// accurate however large xi k becomes.
double hyp2f1_negative_argument(double a, double b, double c, double x);

}    // namespace cohesive_disk
