#include "mode_csv.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <stdexcept>

namespace cohesive_disk {

namespace {

std::ofstream open_csv(const std::string &path, const char *header)
{
  std::ofstream file(path);
  if (!file) throw std::runtime_error("cannot write " + path);
  file << std::setprecision(10) << header << "\n";
  return file;
}

void close_csv(std::ofstream &file, const std::string &path)
{
  file.close();
  if (!file) throw std::runtime_error("error writing " + path);
}

}    // namespace

void write_modes_csv(const std::string &path, const ModeSpectrum &s)
{
  std::ofstream file = open_csv(path, "mode,omega2,omega,participation,zero,negative");
  for (std::size_t m = 0; m < s.omega2.size(); ++m) {
    const double w2 = s.omega2[m];
    const bool zero = std::abs(w2) < s.zero_threshold;
    file << m << "," << w2 << "," << (w2 > 0.0 ? std::sqrt(w2) : 0.0) << "," << s.participation[m]
         << "," << zero << "," << (!zero && w2 < 0.0) << "\n";
  }
  close_csv(file, path);
}

void write_dos_csv(const std::string &path, const DensityOfStates &dos)
{
  std::ofstream file = open_csv(path, "omega_lo,omega_hi,omega,D");
  for (std::size_t b = 0; b < dos.density.size(); ++b)
    file << dos.omega_lo[b] << "," << dos.omega_hi[b] << ","
         << 0.5 * (dos.omega_lo[b] + dos.omega_hi[b]) << "," << dos.density[b] << "\n";
  close_csv(file, path);
}

void write_mode_vectors_csv(const std::string &path, const State &state, const ModeSpectrum &s)
{
  std::ofstream file = open_csv(path, "mode,omega,id,x,y,radius,ux,uy,a_dtheta");
  const long dpd = s.dofs_per_disk;
  for (std::size_t v = 0; v < s.vectors.size(); ++v) {
    const long mode = s.vector_modes[v];
    const double omega = std::sqrt(std::max(0.0, s.omega2[mode]));
    for (std::size_t d = 0; d < state.disks.size(); ++d) {
      const Disk &disk = state.disks[d];
      const double *u = &s.vectors[v][dpd * d];
      file << mode << "," << omega << "," << disk.id << "," << disk.r.x << "," << disk.r.y << ","
           << disk.radius << "," << u[0] << "," << u[1] << "," << (dpd == 3 ? u[2] : 0.0) << "\n";
    }
  }
  close_csv(file, path);
}

}    // namespace cohesive_disk
