#include "core/scenario/body_reader.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <set>

#include "core/scenario/range_readers.hpp"

namespace spinflate::scenario {

namespace {

// `inertia:` either [Ixx, Iyy, Izz] (principal, along the body axes) or three rows of three.
Eigen::Matrix3d read_inertia(const ValueReader& v) {
  const std::string allowed =
      "[Ixx, Iyy, Izz] or [[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]] (kg m^2, about the centroid, "
      "body axes), positive definite with Ixx + Iyy >= Izz and cyclic";
  const std::vector<ValueReader> items = v.as_sequence();
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  if (items.size() == 3 && !items[0].is_sequence()) {
    for (int k = 0; k < 3; ++k) I(k, k) = items[static_cast<size_t>(k)].as_double();
  } else if (items.size() == 3) {
    for (int r = 0; r < 3; ++r) I.row(r) = items[static_cast<size_t>(r)].as_vector3().transpose();
    if ((I - I.transpose()).norm() > 1e-12 * I.norm()) v.fail("the inertia tensor is not symmetric", allowed);
  } else {
    v.fail("expected 3 principal moments or a 3x3 tensor", allowed);
  }
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  if (!(ev(0) > 0.0)) v.fail("the inertia tensor is not positive definite", allowed);
  // Triangle inequalities of the principal moments: any real mass distribution satisfies them.
  if (ev(0) + ev(1) < ev(2) * (1.0 - 1e-12)) v.fail("violates the triangle inequality of principal moments", allowed);
  return I;
}

Eigen::Matrix3d read_axes(MapReader& map) {
  map.expect_keys({"x", "z"});
  const ValueReader xv = map.required("x"), zv = map.required("z");
  const Eigen::Vector3d x = xv.as_vector3(), z = zv.as_vector3();
  const std::string allowed = "{x: [..], z: [..]}: two orthogonal, non-zero directions (y = z × x)";
  if (!(x.norm() > 1e-12)) xv.fail("zero length", allowed);
  if (!(z.norm() > 1e-12)) zv.fail("zero length", allowed);
  if (std::abs(x.normalized().dot(z.normalized())) > 1e-9) zv.fail("not orthogonal to x", allowed);
  map.finish();
  Eigen::Matrix3d A;
  A.col(0) = x.normalized();
  A.col(2) = z.normalized();
  A.col(1) = A.col(2).cross(A.col(0));
  return A;
}

SupportSpec read_support(const ValueReader& v) {
  SupportSpec s;
  const std::string allowed =
      "free, fixed, {type: revolute, axis: [x, y, z], point: [x, y, z]} or {type: spherical, point: [x, y, z]}";
  auto type_of = [&](const ValueReader& t) {
    using T = SupportSpec::Type;
    return t.as_choice<T>({{"free", T::Free}, {"fixed", T::Fixed}, {"revolute", T::Revolute}, {"spherical", T::Spherical}},
                          "unknown support", allowed);
  };
  if (!v.is_map()) {
    s.type = type_of(v);
    if (s.type == SupportSpec::Type::Revolute) v.fail("a revolute support needs its axis", allowed);
    if (s.type == SupportSpec::Type::Spherical) v.fail("a spherical support needs its point", allowed);
    return s;
  }
  MapReader map = v.as_map();
  map.expect_keys({"type", "axis", "point"});
  s.type = type_of(map.required("type"));
  if (s.type == SupportSpec::Type::Revolute) {
    const ValueReader axis = map.required("axis");
    s.axis = axis.as_vector3();
    if (!(s.axis.norm() > 1e-12)) axis.fail("the axis has zero length", "3 numbers, not all zero");
    s.axis.normalize();
    if (const auto point = map.optional("point")) s.point = point->as_vector3();
  } else if (s.type == SupportSpec::Type::Spherical) {
    s.point = map.required("point").as_vector3();
    if (map.has("axis")) map.required("axis").fail("a spherical support has a point, no axis", allowed);
  } else if (map.has("axis") || map.has("point")) {
    map.required(map.has("axis") ? "axis" : "point")
        .fail("only a revolute support has an axis, and only it and a spherical one a point", allowed);
  }
  map.finish();
  return s;
}

BodySpec read_body(const ValueReader& item) {
  MapReader map = item.as_map();
  map.expect_keys({"name", "shape", "mass", "side", "height", "edges", "inertia", "centroid", "axes", "support"});
  BodySpec b;
  const ValueReader name = map.required("name");
  b.name = name.as_string();
  if (b.name.empty() || b.name == "free") name.fail("not a usable body name", "a non-empty name other than 'free'");
  const ValueReader shape = map.required("shape");
  const std::string s = shape.as_string();
  b.mass = read_in_scope(map, "mass", "kg", 1e-9, 1e12);
  if (s == "hexagonal_prism") {
    b.shape = BodySpec::Shape::HexagonalPrism;
    b.side = read_positive(map, "side", "m");
    b.height = read_positive(map, "height", "m");
    if (map.has("edges")) map.required("edges").fail("a hexagonal prism has side and height, not edges", "side, height");
  } else if (s == "box") {
    b.shape = BodySpec::Shape::Box;
    const ValueReader edges = map.required("edges");
    b.edges = edges.as_vector3();
    if (!(b.edges.minCoeff() > 0.0)) edges.fail("every edge must be positive", "[a, b, c] with a, b, c > 0 (m)");
    if (map.has("side") || map.has("height"))
      map.required(map.has("side") ? "side" : "height").fail("a box has edges, not side/height", "edges");
  } else {
    shape.fail("unknown shape", "hexagonal_prism, box");
  }
  if (const auto inertia = map.optional("inertia")) b.inertia = read_inertia(*inertia);
  b.centroid = map.required("centroid").as_vector3();
  if (const auto axes = map.optional("axes")) {
    MapReader a = axes->as_map();
    b.axes = read_axes(a);
  }
  if (const auto support = map.optional("support")) b.support = read_support(*support);
  map.finish();
  return b;
}

}  // namespace

std::vector<BodySpec> read_bodies(const ValueReader& list) {
  std::vector<BodySpec> bodies;
  std::set<std::string> names;
  for (const ValueReader& item : list.as_sequence()) {
    bodies.push_back(read_body(item));
    if (!names.insert(bodies.back().name).second)
      item.fail("a second body named '" + bodies.back().name + "'", "unique body names");
  }
  return bodies;
}

std::vector<JointSpec> read_joints(const ValueReader& list, const std::vector<BodySpec>& bodies) {
  std::string names;
  for (const auto& b : bodies) names += (names.empty() ? "" : ", ") + b.name;
  const std::string allowed = "{type: spherical, bodies: [A, B], point: [x, y, z]} with A, B two of: " +
                              (names.empty() ? std::string("(no bodies)") : names);
  std::vector<JointSpec> joints;
  for (const ValueReader& item : list.as_sequence()) {
    MapReader map = item.as_map();
    map.expect_keys({"type", "bodies", "point"});
    JointSpec j;
    j.type = map.required("type").as_choice<JointSpec::Type>({{"spherical", JointSpec::Type::Spherical}},
                                                              "unknown joint type", "spherical");
    const ValueReader pair = map.required("bodies");
    const std::vector<ValueReader> two = pair.as_sequence();
    if (two.size() != 2) pair.fail("a joint joins exactly two bodies", allowed);
    j.body_a = two[0].as_string();
    j.body_b = two[1].as_string();
    for (size_t k = 0; k < 2; ++k) {
      bool known = false;
      for (const auto& b : bodies) known = known || b.name == two[k].as_string();
      if (!known) two[k].fail("no body of that name", allowed);
    }
    if (j.body_a == j.body_b) two[1].fail("a body joined to itself", "two different bodies");
    j.point = map.required("point").as_vector3();
    map.finish();
    joints.push_back(j);
  }
  return joints;
}

TubeEndsSpec read_tube_ends(const ValueReader& value, const std::vector<BodySpec>& bodies) {
  MapReader map = value.as_map();
  map.expect_keys({"root", "tip", "ring"});
  std::string names = "free";
  for (const auto& b : bodies) names += ", " + b.name;
  TubeEndsSpec ends;
  for (const char* key : {"root", "tip"}) {
    const auto v = map.optional(key);
    if (!v) continue;
    std::string name = v->as_string();
    if (name == "free") name.clear();
    bool known = name.empty();
    for (const auto& b : bodies) known = known || b.name == name;
    if (!known) v->fail("no body of that name", names);
    (std::string(key) == "root" ? ends.root : ends.tip) = name;
  }
  using Ring = TubeEndsSpec::Ring;
  if (const auto ring = map.optional("ring"))
    ends.ring = ring->as_choice<Ring>({{"pinned", Ring::Pinned}, {"rigid", Ring::Rigid}}, "unknown end-ring attachment",
                                      "pinned (ring node positions joined to the body), rigid (positions and ring tangents)");
  map.finish();
  return ends;
}

}  // namespace spinflate::scenario
