#include "modal/sweep/sweep_serialize.hpp"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace spinflate::modal {

namespace {

class Writer {
 public:
  explicit Writer(std::vector<char>& b) : b_(b) {}
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const char* p = reinterpret_cast<const char*>(&v);
    b_.insert(b_.end(), p, p + sizeof(T));
  }
  void raw(const void* p, size_t bytes) {
    const char* c = static_cast<const char*>(p);
    b_.insert(b_.end(), c, c + bytes);
  }
  void str(const std::string& s) {
    pod<std::uint64_t>(s.size());
    raw(s.data(), s.size());
  }
  template <class M>
  void matrix(const M& m) {
    pod<std::int64_t>(m.rows());
    pod<std::int64_t>(m.cols());
    raw(m.data(), sizeof(typename M::Scalar) * static_cast<size_t>(m.size()));
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod<std::uint64_t>(v.size());
    raw(v.data(), sizeof(T) * v.size());
  }

 private:
  std::vector<char>& b_;
};

class Reader {
 public:
  explicit Reader(const std::vector<char>& b) : b_(b) {}
  template <class T>
  T pod() {
    T v;
    take(&v, sizeof(T));
    return v;
  }
  std::string str() {
    std::string s(checked_size(pod<std::uint64_t>(), 1), '\0');
    take(s.data(), s.size());
    return s;
  }
  template <class M>
  void matrix(M& m) {
    const auto r = pod<std::int64_t>(), c = pod<std::int64_t>();
    if (r < 0 || c < 0) throw std::runtime_error("unpack_lines: negative matrix size");
    checked_size(static_cast<std::uint64_t>(r) * static_cast<std::uint64_t>(c), sizeof(typename M::Scalar));
    m.resize(r, c);
    take(m.data(), sizeof(typename M::Scalar) * static_cast<size_t>(m.size()));
  }
  template <class T>
  void vec(std::vector<T>& v) {
    v.resize(checked_size(pod<std::uint64_t>(), sizeof(T)));
    take(v.data(), sizeof(T) * v.size());
  }
  bool done() const { return at_ == b_.size(); }

 private:
  size_t checked_size(std::uint64_t count, size_t element) const {
    if (count > (b_.size() - at_) / element) throw std::runtime_error("unpack_lines: truncated buffer");
    return static_cast<size_t>(count);
  }
  void take(void* out, size_t bytes) {
    if (bytes > b_.size() - at_) throw std::runtime_error("unpack_lines: truncated buffer");
    std::memcpy(out, b_.data() + at_, bytes);
    at_ += bytes;
  }
  const std::vector<char>& b_;
  size_t at_ = 0;
};

constexpr std::uint32_t kMagic = 0x53574c31;  // "SWL1"

}  // namespace

void pack_lines(const std::vector<SweepLine>& lines, const std::vector<CriticalPoint>& critical,
                std::vector<char>& buffer) {
  Writer w(buffer);
  w.pod(kMagic);
  w.pod<std::uint64_t>(lines.size());
  for (const auto& l : lines) {
    w.pod(l.fixed);
    w.vec(l.parameter);
    w.matrix(l.frequency_hz);
    w.matrix(l.real_part);
    w.matrix(l.mac);
    w.pod<std::uint64_t>(l.labels.size());
    for (const auto& row : l.labels) {
      w.pod<std::uint64_t>(row.size());
      for (const auto& s : row) w.str(s);
    }
    w.vec(l.newton_iterations);
    w.vec(l.residual);
    w.pod<std::uint64_t>(l.node_displacement.size());
    for (const auto& m : l.node_displacement) w.matrix(m);
    w.pod<std::uint64_t>(l.events.size());
    for (const auto& e : l.events) w.pod(e);
    w.pod<std::uint8_t>(l.complete ? 1 : 0);
    w.str(l.message);
  }
  w.pod<std::uint64_t>(critical.size());
  for (const auto& c : critical) {
    w.pod(c.kind);
    w.pod(c.line);
    w.pod(c.mode);
    w.str(c.label);
    w.pod(c.parameter);
    w.pod(c.spin);
    w.pod(c.pressure);
    w.pod(c.bracket);
    w.str(c.description);
  }
}

void unpack_lines(const std::vector<char>& buffer, std::vector<SweepLine>& lines, std::vector<CriticalPoint>& critical) {
  Reader r(buffer);
  if (r.pod<std::uint32_t>() != kMagic) throw std::runtime_error("unpack_lines: not a packed sweep");
  auto count = [&]() {
    const auto c = r.pod<std::uint64_t>();
    if (c > buffer.size()) throw std::runtime_error("unpack_lines: bad count");
    return static_cast<size_t>(c);
  };
  const size_t n = count();
  for (size_t k = 0; k < n; ++k) {
    SweepLine l;
    l.fixed = r.pod<double>();
    r.vec(l.parameter);
    r.matrix(l.frequency_hz);
    r.matrix(l.real_part);
    r.matrix(l.mac);
    l.labels.resize(count());
    for (auto& row : l.labels) {
      row.resize(count());
      for (auto& s : row) s = r.str();
    }
    r.vec(l.newton_iterations);
    r.vec(l.residual);
    l.node_displacement.resize(count());
    for (auto& m : l.node_displacement) r.matrix(m);
    l.events.resize(count());
    for (auto& e : l.events) e = r.pod<CurveEvent>();
    l.complete = r.pod<std::uint8_t>() != 0;
    l.message = r.str();
    lines.push_back(std::move(l));
  }
  const size_t nc = count();
  for (size_t k = 0; k < nc; ++k) {
    CriticalPoint c;
    c.kind = r.pod<CriticalPoint::Kind>();
    c.line = r.pod<int>();
    c.mode = r.pod<int>();
    c.label = r.str();
    c.parameter = r.pod<double>();
    c.spin = r.pod<double>();
    c.pressure = r.pod<double>();
    c.bracket = r.pod<double>();
    c.description = r.str();
    critical.push_back(std::move(c));
  }
  if (!r.done()) throw std::runtime_error("unpack_lines: trailing bytes");
}

}  // namespace spinflate::modal
