#include "modal/tracking/parity.hpp"

#include <stdexcept>
#include <string>

namespace spinflate::modal {

int z_parity(const Eigen::VectorXcd& phi, double tolerance) {
  if (phi.size() % 3 != 0)
    throw std::invalid_argument("z_parity: length " + std::to_string(phi.size()) +
                                " is not a multiple of 3 (coordinates are 3-vectors)");
  if (!(tolerance >= 0.0 && tolerance <= 1.0))
    throw std::invalid_argument("z_parity: tolerance " + std::to_string(tolerance) + " is outside [0, 1]");
  const double norm = phi.norm();
  if (norm == 0.0) return 0;

  Eigen::VectorXcd reflected = phi;  // P φ: z components of every 3-vector change sign
  for (Eigen::Index k = 2; k < reflected.size(); k += 3) reflected(k) = -reflected(k);
  if ((reflected - phi).norm() <= tolerance * norm) return +1;
  if ((reflected + phi).norm() <= tolerance * norm) return -1;
  return 0;
}

}  // namespace spinflate::modal
