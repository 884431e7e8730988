#include "engine/io/vtk_writer.hpp"

#include <filesystem>
#include <fstream>

#include "engine/core/errors.hpp"

namespace triaxcal::engine {

void write_vtk_snapshot(const std::string& path, const Particles& p) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw InputError(path + ": cannot write VTK snapshot");
    out.precision(9);
    const std::size_t n = p.size();
    out << "# vtk DataFile Version 3.0\ntriaxcal particles\nASCII\nDATASET POLYDATA\n";
    out << "POINTS " << n << " double\n";
    for (std::size_t i = 0; i < n; ++i) out << p.x[i] << ' ' << p.y[i] << ' ' << p.z[i] << '\n';
    out << "VERTICES " << n << ' ' << 2 * n << '\n';
    for (std::size_t i = 0; i < n; ++i) out << "1 " << i << '\n';
    out << "POINT_DATA " << n << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
    for (std::size_t i = 0; i < n; ++i) out << p.radius[i] << '\n';
    out << "SCALARS id long 1\nLOOKUP_TABLE default\n";
    for (std::size_t i = 0; i < n; ++i) out << p.id[i] << '\n';
    out << "VECTORS velocity double\n";
    for (std::size_t i = 0; i < n; ++i) out << p.vx[i] << ' ' << p.vy[i] << ' ' << p.vz[i] << '\n';
    if (!out) throw InputError(path + ": write failed");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace triaxcal::engine
