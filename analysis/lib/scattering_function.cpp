#include "scattering_function.h"

#include <fftw3.h>
#include <sys/mman.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <stdexcept>

namespace cohesive_disk {

std::vector<double> k_bin_edges(double k_min, double k_max, int count, bool logarithmic)
{
  if (!(k_max > k_min) || !(k_min > 0.0) || count < 1)
    throw std::invalid_argument("k bins need 0 < k_min < k_max and at least one bin");
  std::vector<double> e(count + 1);
  for (int b = 0; b <= count; ++b) {
    const double f = static_cast<double>(b) / count;
    e[b] = logarithmic ? k_min * std::pow(k_max / k_min, f) : k_min + (k_max - k_min) * f;
  }
  return e;
}

namespace {

// The FFT grid (up to a few GB): 2 MB aligned and advised to use transparent huge pages, since
// faulting in 4 kB pages costs more than the transform itself on a 10^8-node grid.
struct FftwBuffer {
  explicit FftwBuffer(std::size_t n)
  {
    constexpr std::size_t huge_page = std::size_t(1) << 21;
    bytes = (n * sizeof(double) + huge_page - 1) / huge_page * huge_page;
    data = static_cast<double *>(std::aligned_alloc(huge_page, bytes));
    if (!data)
      throw std::runtime_error("cannot allocate the FFT grid (" + std::to_string(bytes) +
                               " bytes)");
    madvise(data, bytes, MADV_HUGEPAGE);    // a hint: ignored where unsupported
  }
  ~FftwBuffer() { std::free(data); }
  FftwBuffer(const FftwBuffer &) = delete;
  FftwBuffer &operator=(const FftwBuffer &) = delete;
  double *data = nullptr;
  std::size_t bytes = 0;
};

// Copies the indicator into an in-place r2c buffer (rows padded to 2 (nx/2 + 1)) and transforms.
void forward_fft(const SolidIndicator &g, FftwBuffer &buf)
{
  const long padded = 2 * (g.nx / 2 + 1);
  for (long iy = 0; iy < g.ny; ++iy) {
    double *row = buf.data + iy * padded;
    for (long ix = 0; ix < g.nx; ++ix)
      row[ix] = g.at(ix, iy);
  }
  fftw_plan plan = fftw_plan_dft_r2c_2d(static_cast<int>(g.ny), static_cast<int>(g.nx), buf.data,
                                        reinterpret_cast<fftw_complex *>(buf.data), FFTW_ESTIMATE);
  if (!plan) throw std::runtime_error("FFTW: cannot plan the transform");
  fftw_execute(plan);
  fftw_destroy_plan(plan);
}

}    // namespace

double fft_power_sum(const SolidIndicator &g)
{
  const long half = g.nx / 2 + 1;
  FftwBuffer buf(static_cast<std::size_t>(g.ny) * 2 * half);
  forward_fft(g, buf);
  double s = 0.0;
  for (std::size_t q = 0; q < static_cast<std::size_t>(g.ny) * 2 * half; ++q)
    s += buf.data[q] * buf.data[q];
  return s;
}

BinnedIntensity scattering_function(const SolidIndicator &g, const std::vector<double> &edges)
{
  const long half = g.nx / 2 + 1;
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  FftwBuffer buf(static_cast<std::size_t>(g.ny) * 2 * half);
  forward_fft(g, buf);
  const auto transformed = clock::now();
  const std::size_t nb = edges.size() - 1;
  BinnedIntensity out;
  out.edges = edges;
  out.k_sum.assign(nb, 0.0);
  out.I_sum.assign(nb, 0.0);
  out.I2_sum.assign(nb, 0.0);
  out.n_modes.assign(nb, 0.0);
  out.phi_grid = g.solid_fraction();
  const double area = g.area(), cell = g.dx * g.dy;
  const double lx = g.nx * g.dx, ly = g.ny * g.dy;
  const auto *x = reinterpret_cast<const fftw_complex *>(buf.data);
  double total = 0.0;
  for (long iy = 0; iy < g.ny; ++iy) {
    const long my = iy <= g.ny / 2 ? iy : iy - g.ny;
    const double ky = 2.0 * M_PI * my / ly;
    // |k| grows along the row: walk the bins with it instead of searching for each mode.
    long b = std::upper_bound(edges.begin(), edges.end(), std::fabs(ky)) - edges.begin() - 1;
    for (long ix = 0; ix < half; ++ix) {
      // Half plane of the r2c output: every column but kx = 0 (and the Nyquist column of an
      // even grid) stands for itself and its conjugate mirror.
      const double w = (ix == 0 || (g.nx % 2 == 0 && ix == g.nx / 2)) ? 1.0 : 2.0;
      const fftw_complex &v = x[iy * half + ix];
      const double intensity = (v[0] * v[0] + v[1] * v[1]) * cell * cell / area;
      total += w * intensity;
      if (ix == 0 && iy == 0) {
        out.I_zero = intensity;
        continue;
      }
      const double kx = 2.0 * M_PI * ix / lx, k = std::sqrt(kx * kx + ky * ky);
      while (b + 1 < static_cast<long>(edges.size()) && k >= edges[b + 1])
        ++b;
      if (b < 0 || b >= static_cast<long>(nb)) continue;
      out.k_sum[b] += w * k;
      out.I_sum[b] += w * intensity;
      out.I2_sum[b] += w * intensity * intensity;
      out.n_modes[b] += w;
    }
  }
  out.sum_I_over_A = total / area;
  out.fft_seconds = std::chrono::duration<double>(transformed - start).count();
  out.binning_seconds = std::chrono::duration<double>(clock::now() - transformed).count();
  return out;
}

double speckle_error(double mean_I, double modes)
{
  return mean_I / std::sqrt(std::max(1.0, 0.5 * modes));
}

ScatteringCurve average_intensity(const std::vector<BinnedIntensity> &states)
{
  ScatteringCurve c;
  if (states.empty()) return c;
  const std::size_t nb = states.front().edges.size() - 1;
  for (std::size_t b = 0; b < nb; ++b) {
    double k_sum = 0, modes = 0, mean_sum = 0, mean2_sum = 0, speckle2_sum = 0;
    int n = 0;
    for (const BinnedIntensity &s : states) {
      if (s.n_modes[b] <= 0.0) continue;
      const double mean = s.I_sum[b] / s.n_modes[b];
      k_sum += s.k_sum[b];
      modes += s.n_modes[b];
      mean_sum += mean;
      mean2_sum += mean * mean;
      speckle2_sum += std::pow(speckle_error(mean, s.n_modes[b]), 2);
      ++n;
    }
    if (n == 0) continue;
    const double mean = mean_sum / n;
    double err;
    if (n > 1) {
      const double var = std::max(0.0, (mean2_sum - n * mean * mean) / (n - 1));
      err = std::sqrt(var / n);
    } else {
      err = speckle_error(mean, modes);
    }
    c.k.push_back(k_sum / modes);
    c.I.push_back(mean);
    c.I_err.push_back(err);
    c.I_err_modes.push_back(std::sqrt(speckle2_sum) / n);
    c.k_lo.push_back(states.front().edges[b]);
    c.k_hi.push_back(states.front().edges[b + 1]);
    c.n_modes.push_back(modes);
    c.n_states.push_back(n);
  }
  return c;
}

}    // namespace cohesive_disk
