#include "core/model/system_model.hpp"

#include <stdexcept>

namespace spinflate::model {


SystemModel::SystemModel(ShellModel tube, std::vector<BodyModel> bodies, constraints::ConstraintSet constraints,
                         std::vector<CapModel> caps, SolverChoices solver)
    : tube_(std::move(tube)),
      bodies_(std::move(bodies)),
      constraints_(std::move(constraints)),
      caps_(std::move(caps)),
      solver_(solver) {
  n_ = tube_.n_coordinates() + body::kNcfCoords * static_cast<int>(bodies_.size());
  if (constraints_.n_coordinates() != n_)
    throw std::invalid_argument("SystemModel: the constraint set was built for another coordinate count");
  q0_.resize(n_);
  q0_.head(tube_.n_coordinates()) = tube_.reference_coordinates();
  for (size_t b = 0; b < bodies_.size(); ++b) {
    const int expected = tube_.n_coordinates() + body::kNcfCoords * static_cast<int>(b);
    if (bodies_[b].offset != expected) throw std::invalid_argument("SystemModel: body offsets out of order");
    q0_.segment<body::kNcfCoords>(expected) = body::reference_coordinates(bodies_[b].frame);
  }
  for (const auto& c : caps_)
    if (c.body < 0 || c.body >= static_cast<int>(bodies_.size()))
      throw std::invalid_argument("SystemModel: cap '" + c.name + "' refers to a body that does not exist");
  // Pressure tables depend only on the element size: one per distinct (a, b).
  const auto& mesh = tube_.mesh();
  for (int e = 0; e < tube_.n_elements(); ++e) {
    const double a = mesh.element_a[static_cast<size_t>(e)], b = mesh.element_b[static_cast<size_t>(e)];
    int found = -1;
    for (size_t k = 0; k < pressure_refs_.size(); ++k)
      if (pressure_refs_[k].a == a && pressure_refs_[k].b == b) found = static_cast<int>(k);
    if (found < 0) {
      pressure_refs_.push_back(shell::make_pressure_reference(a, b));
      found = static_cast<int>(pressure_refs_.size()) - 1;
    }
    pressure_ref_of_.push_back(found);
  }
  M_ = build_mass_matrix();
  frame_ = rotating_frame_matrices(M_);
  K0_ = tangent_stiffness(q0_, Eigen::VectorXd());
  stiffness_scale_ = K0_.diagonal().cwiseAbs().mean();
  // Rigid bodies alone have no stiffness: scale the constraint rows as a stiffness of their
  // mass with a time scale of 0.1 s, s = mean|diag M| / (0.1 s)^2. Measured on the double
  // pendulum (tests/cli/test_cli_transient.cpp) at index 3, atol_position 1e-9: with mean|diag M|
  // alone the multipliers' Newton round-off stops the run at t = 5e-6 s; x1e2 ... x1e6 all run,
  // their periods equal to 1e-5.
  if (!(stiffness_scale_ > 0.0) && n_ > 0) stiffness_scale_ = M_.diagonal().cwiseAbs().mean() / (0.1 * 0.1);
}

Eigen::VectorXd SystemModel::elastic_force(const Eigen::VectorXd& q) const {
  Eigen::VectorXd F = Eigen::VectorXd::Zero(n_);
  add_elastic_force(tube_, q, F);
  return F;
}

Eigen::VectorXd SystemModel::pressure_load(const Eigen::VectorXd& q, double pressure) const {
  Eigen::VectorXd Q = Eigen::VectorXd::Zero(n_);
  add_pressure_load(q, pressure, 1.0, Q);
  return Q;
}

void SystemModel::add_pressure_load(const Eigen::VectorXd& q, double pressure, double scale, Eigen::VectorXd& Q) const {
  if (pressure == 0.0) return;
  shell::ElementVector qe;
  for (int e = 0; e < tube_.n_elements(); ++e) {
    shell::pressure_load(pressure_refs_[static_cast<size_t>(pressure_ref_of_[static_cast<size_t>(e)])],
                         tube_.gather(e, q), pressure, qe);
    const int* vec = tube_.pattern().element_vectors(e);
    for (int j = 0; j < shell::kVectorsPerElement; ++j) Q.segment<3>(3 * vec[j]) += scale * qe.segment<3>(3 * j);
  }
  body::NcfVector qc;
  for (const auto& c : caps_) {
    const int o = bodies_[static_cast<size_t>(c.body)].offset;
    shell::cap_pressure_load(c.cap, q.segment<body::kNcfCoords>(o), pressure, qc);
    Q.segment<body::kNcfCoords>(o) += scale * qc;
  }
}

double SystemModel::enclosed_volume(const Eigen::VectorXd& q) const {
  double v = 0.0;
  for (int e = 0; e < tube_.n_elements(); ++e)
    v += shell::enclosed_volume(pressure_refs_[static_cast<size_t>(pressure_ref_of_[static_cast<size_t>(e)])],
                                tube_.gather(e, q));
  for (const auto& c : caps_)
    v += shell::cap_enclosed_volume(c.cap, q.segment<body::kNcfCoords>(bodies_[static_cast<size_t>(c.body)].offset));
  return v;
}

double SystemModel::total_mass() const {
  double m = tube_.total_mass();
  for (const auto& b : bodies_) m += b.inertia.mass;
  return m;
}

SparseMatrix SystemModel::build_mass_matrix() const {
  SparseMatrix Mt = make_matrix(tube_);
  assemble_mass(tube_, Mt);
  assembly::FixedPatternAssembler a(n_, n_);
  assembly::FixedPatternAssembler::BlockSlots slots;
  SparseMatrix M;
  a.begin(M);
  a.add(Mt, 0, 0, 1.0, false, slots);
  for (const auto& b : bodies_) {
    const body::NcfMatrix mb = body::ncf_mass_matrix(b.mass_scalar);
    for (int i = 0; i < body::kNcfCoords; ++i)
      for (int j = 0; j < body::kNcfCoords; ++j)
        if (mb(i, j) != 0.0) a.add(b.offset + i, b.offset + j, mb(i, j));
  }
  a.end(M);
  return M;
}

void SystemModel::residual_force(const Eigen::VectorXd& q, const LoadState& load, Eigen::VectorXd& r) const {
  r.setZero(n_);  // no allocation once r has the size
  add_elastic_force(tube_, q, r);
  add_pressure_load(q, load.pressure, -1.0, r);
  if (load.spin != 0.0) r.noalias() -= (load.spin * load.spin) * (frame_.Pc * q);
  if (load.spin_acceleration != 0.0) r.noalias() += load.spin_acceleration * (frame_.G * q);
}

void SystemModel::add_tangent(const Eigen::VectorXd& q, const Eigen::VectorXd& lambda, const LoadState& load,
                              bool constraint_hessian, assembly::FixedPatternAssembler& into, int r0, int c0,
                              TangentWorkspace& w) const {
  if (w.tube.rows() != tube_.n_coordinates() || w.tube.nonZeros() == 0) w.tube = make_matrix(tube_);
  w.extra.clear();
  assemble_elastic_force_stiffness(tube_, q, w.force, w.tube);  // reads the tube's part of q
  if (load.pressure != 0.0) {
    // K_p = −∂Q/∂q of the wall (P2) has the element connectivity: added into the tube's block.
    shell::ElementVector qe;
    shell::ElementMatrix ke;
    for (int e = 0; e < tube_.n_elements(); ++e) {
      shell::pressure_load_stiffness(pressure_refs_[static_cast<size_t>(pressure_ref_of_[static_cast<size_t>(e)])],
                                     tube_.gather(e, q), load.pressure, qe, ke);
      tube_.pattern().scatter(e, ke.data(), w.tube);
    }
    body::NcfVector qc;
    body::NcfMatrix kc;
    for (const auto& c : caps_) {
      const int o = bodies_[static_cast<size_t>(c.body)].offset;
      shell::cap_pressure_load_stiffness(c.cap, q.segment<body::kNcfCoords>(o), load.pressure, qc, kc);
      for (int j = 0; j < body::kNcfCoords; ++j)
        for (int i = 0; i < body::kNcfCoords; ++i)
          if (kc(i, j) != 0.0) w.extra.emplace_back(o + i, o + j, kc(i, j));
    }
  }
  if (constraint_hessian && lambda.size() > 0) {
    if (lambda.size() != constraints_.n_equations())
      throw std::invalid_argument("SystemModel::add_tangent: lambda has the wrong size");
    constraints_.hessian_weighted(lambda, w.extra);
  }
  into.add(w.tube, r0, c0, 1.0, false, w.tube_slots);
  into.add(w.extra, r0, c0);
  if (load.spin != 0.0) into.add(frame_.Pc, r0, c0, -load.spin * load.spin, false, w.centrifugal_slots);
  if (load.spin_acceleration != 0.0) into.add(frame_.G, r0, c0, load.spin_acceleration, false, w.euler_slots);
}

SparseMatrix SystemModel::tangent(const Eigen::VectorXd& q, const Eigen::VectorXd& lambda, const LoadState& load,
                                  bool constraint_hessian) const {
  assembly::FixedPatternAssembler a(n_, n_);
  TangentWorkspace w;
  SparseMatrix K;
  a.begin(K);
  add_tangent(q, lambda, load, constraint_hessian, a, 0, 0, w);
  a.end(K);
  return K;
}

SparseMatrix SystemModel::constraint_jacobian(const Eigen::VectorXd& q) const {
  SparseMatrix J;
  constraints_.jacobian(q, J);
  return J;
}

void SystemModel::constraint_jacobian(const Eigen::VectorXd& q, SparseMatrix& J) const { constraints_.jacobian(q, J); }

}  // namespace spinflate::model
