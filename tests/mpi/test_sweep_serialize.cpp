// pack_lines / unpack_lines: what the MPI ranks send arrives bit for bit, several packs append,
// and a damaged buffer is an error, not garbage.
#include <gtest/gtest.h>

#include <cmath>

#include "modal/sweep/sweep_serialize.hpp"

namespace md = spinflate::modal;

namespace {
md::SweepLine line(double fixed, int points, int modes) {
  md::SweepLine l;
  l.fixed = fixed;
  for (int k = 0; k < points; ++k) l.parameter.push_back(0.1 * k + std::sqrt(2.0));
  l.frequency_hz = Eigen::MatrixXd::Random(points, modes);
  l.real_part = Eigen::MatrixXd::Random(points, modes) * 1e-12;
  l.mac = Eigen::MatrixXd::Random(points, modes).cwiseAbs();
  for (int k = 0; k < points; ++k) {
    l.labels.emplace_back();
    for (int j = 0; j < modes; ++j) l.labels.back().push_back(j % 2 ? "in_plane_bending" : "torsion_breathing");
    l.newton_iterations.push_back(k + 2);
    l.residual.push_back(1e-11 * (k + 1));
    l.node_displacement.push_back(Eigen::MatrixXf::Random(modes, 9));
  }
  md::CurveEvent e;
  e.kind = md::CurveEvent::Kind::Veering;
  e.a = 0;
  e.b = 1;
  e.interval = 1;
  e.parameter = 1.0 / 3.0;
  e.gap_hz = 0.01;
  l.events.push_back(e);
  l.complete = points > 2;
  l.message = l.complete ? "" : "stopped before Omega = 3 rad/s: no equilibrium";
  return l;
}
}  // namespace

TEST(SweepSerialize, RoundTripIsExact) {
  const std::vector<md::SweepLine> lines{line(0.0, 3, 4), line(2000.0, 2, 4)};
  md::CriticalPoint c;
  c.kind = md::CriticalPoint::Kind::ZeroFrequency;
  c.line = 1;
  c.mode = 2;
  c.label = "in_plane_bending";
  c.parameter = std::acos(-1.0);
  c.description = "zero_frequency of tracked mode 3";
  std::vector<char> buffer;
  md::pack_lines(lines, {c}, buffer);
  std::vector<md::SweepLine> back;
  std::vector<md::CriticalPoint> crit;
  md::unpack_lines(buffer, back, crit);
  ASSERT_EQ(back.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back[i].fixed, lines[i].fixed);
    EXPECT_EQ(back[i].parameter, lines[i].parameter);
    EXPECT_EQ(back[i].frequency_hz, lines[i].frequency_hz);  // bit for bit
    EXPECT_EQ(back[i].real_part, lines[i].real_part);
    EXPECT_EQ(back[i].mac, lines[i].mac);
    EXPECT_EQ(back[i].labels, lines[i].labels);
    EXPECT_EQ(back[i].newton_iterations, lines[i].newton_iterations);
    EXPECT_EQ(back[i].residual, lines[i].residual);
    ASSERT_EQ(back[i].node_displacement.size(), lines[i].node_displacement.size());
    for (size_t k = 0; k < lines[i].node_displacement.size(); ++k)
      EXPECT_EQ(back[i].node_displacement[k], lines[i].node_displacement[k]);
    ASSERT_EQ(back[i].events.size(), 1u);
    EXPECT_EQ(back[i].events[0].kind, md::CurveEvent::Kind::Veering);
    EXPECT_EQ(back[i].events[0].parameter, 1.0 / 3.0);
    EXPECT_EQ(back[i].complete, lines[i].complete);
    EXPECT_EQ(back[i].message, lines[i].message);
  }
  ASSERT_EQ(crit.size(), 1u);
  EXPECT_EQ(crit[0].kind, c.kind);
  EXPECT_EQ(crit[0].line, 1);
  EXPECT_EQ(crit[0].parameter, c.parameter);
  EXPECT_EQ(crit[0].description, c.description);
}

TEST(SweepSerialize, DamagedBuffersAreRejected) {
  std::vector<char> buffer;
  md::pack_lines({line(0.0, 3, 2)}, {}, buffer);
  std::vector<md::SweepLine> l;
  std::vector<md::CriticalPoint> c;
  for (size_t cut : {size_t{0}, size_t{3}, buffer.size() / 2, buffer.size() - 1}) {
    std::vector<char> part(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(cut));
    l.clear();
    c.clear();
    EXPECT_THROW(md::unpack_lines(part, l, c), std::runtime_error) << "cut at " << cut;
  }
  std::vector<char> longer = buffer;
  longer.push_back('x');
  EXPECT_THROW(md::unpack_lines(longer, l, c), std::runtime_error);
  std::vector<char> wrong = buffer;
  wrong[0] ^= 0x5a;
  EXPECT_THROW(md::unpack_lines(wrong, l, c), std::runtime_error);
}
