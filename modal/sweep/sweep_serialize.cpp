#include "modal/sweep/sweep_serialize.hpp"

#include <cstdint>
#include <cstring>
#include <iterator>
#include <stdexcept>
#include <type_traits>

namespace spinflate::modal {

namespace {

// Writer and Reader offer the same calls on non-const references, so that one field list per
// type (line_fields, critical_fields) defines both directions of the format.
class Writer {
 public:
  explicit Writer(std::vector<char>& b) : b_(b) {}
  template <class T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    raw(&v, sizeof(T));
  }
  void flag(const bool& v) { pod<std::uint8_t>(v ? 1 : 0); }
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
  /// A count, then each element through `each`.
  template <class T, class F>
  void list(std::vector<T>& v, F&& each) {
    pod<std::uint64_t>(v.size());
    for (auto& x : v) each(x);
  }

 private:
  void raw(const void* p, size_t bytes) {
    const char* c = static_cast<const char*>(p);
    b_.insert(b_.end(), c, c + bytes);
  }
  std::vector<char>& b_;
};

class Reader {
 public:
  explicit Reader(const std::vector<char>& b) : b_(b) {}
  template <class T>
  void pod(T& v) {
    take(&v, sizeof(T));
  }
  void flag(bool& v) {
    std::uint8_t x = 0;
    pod(x);
    v = x != 0;
  }
  void str(std::string& s) {
    s.assign(checked_size(count(), 1), '\0');
    take(s.data(), s.size());
  }
  template <class M>
  void matrix(M& m) {
    std::int64_t r = 0, c = 0;
    pod(r);
    pod(c);
    if (r < 0 || c < 0) throw std::runtime_error("unpack_lines: negative matrix size");
    checked_size(static_cast<std::uint64_t>(r) * static_cast<std::uint64_t>(c), sizeof(typename M::Scalar));
    m.resize(r, c);
    take(m.data(), sizeof(typename M::Scalar) * static_cast<size_t>(m.size()));
  }
  template <class T>
  void vec(std::vector<T>& v) {
    v.resize(checked_size(count(), sizeof(T)));
    take(v.data(), sizeof(T) * v.size());
  }
  /// Every element takes at least one byte: a count beyond the bytes left is corrupt.
  template <class T, class F>
  void list(std::vector<T>& v, F&& each) {
    v.resize(checked_size(count(), 1));
    for (auto& x : v) each(x);
  }
  bool done() const { return at_ == b_.size(); }

 private:
  std::uint64_t count() {
    std::uint64_t c = 0;
    pod(c);
    return c;
  }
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

template <class Archive>
void line_fields(Archive& a, SweepLine& l) {
  a.pod(l.fixed);
  a.vec(l.parameter);
  a.matrix(l.frequency_hz);
  a.matrix(l.real_part);
  a.matrix(l.mac);
  a.list(l.labels, [&](std::vector<std::string>& row) { a.list(row, [&](std::string& s) { a.str(s); }); });
  a.vec(l.newton_iterations);
  a.vec(l.residual);
  a.list(l.node_displacement, [&](auto& m) { a.matrix(m); });
  a.list(l.events, [&](CurveEvent& e) { a.pod(e); });
  a.flag(l.complete);
  a.str(l.message);
}

template <class Archive>
void critical_fields(Archive& a, CriticalPoint& c) {
  a.pod(c.kind);
  a.pod(c.line);
  a.pod(c.mode);
  a.str(c.label);
  a.pod(c.parameter);
  a.pod(c.spin);
  a.pod(c.pressure);
  a.pod(c.bracket);
  a.str(c.description);
}

}  // namespace

// The writer reads through non-const references only to share the field lists: it changes nothing.
void pack_lines(const std::vector<SweepLine>& lines, const std::vector<CriticalPoint>& critical,
                std::vector<char>& buffer) {
  Writer w(buffer);
  w.pod(kMagic);
  w.list(const_cast<std::vector<SweepLine>&>(lines), [&](SweepLine& l) { line_fields(w, l); });
  w.list(const_cast<std::vector<CriticalPoint>&>(critical), [&](CriticalPoint& c) { critical_fields(w, c); });
}

void unpack_lines(const std::vector<char>& buffer, std::vector<SweepLine>& lines, std::vector<CriticalPoint>& critical) {
  Reader r(buffer);
  std::uint32_t magic = 0;
  r.pod(magic);
  if (magic != kMagic) throw std::runtime_error("unpack_lines: not a packed sweep");
  std::vector<SweepLine> l;
  std::vector<CriticalPoint> c;
  r.list(l, [&](SweepLine& x) { line_fields(r, x); });
  r.list(c, [&](CriticalPoint& x) { critical_fields(r, x); });
  if (!r.done()) throw std::runtime_error("unpack_lines: trailing bytes");
  lines.insert(lines.end(), std::make_move_iterator(l.begin()), std::make_move_iterator(l.end()));
  critical.insert(critical.end(), std::make_move_iterator(c.begin()), std::make_move_iterator(c.end()));
}

}  // namespace spinflate::modal
