#include "orbifold/groups/group_json.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include "orbifold/core/errors.h"
#include "orbifold/groups/verify.h"

namespace orb {

using nlohmann::json;
using Vec = Eigen::Vector2d;

// ------------------------------------------------------------------ expressions

namespace {

class ExprParser {
public:
  explicit ExprParser(const std::string& s) : s_(s) {}
  double parse() {
    skip();
    if (pos_ >= s_.size()) error("empty expression");
    const double v = expr();
    skip();
    if (pos_ < s_.size()) error(std::string("unexpected '") + s_[pos_] + "'");
    if (!std::isfinite(v)) error("result is not finite");
    return v;
  }

private:
  [[noreturn]] void error(const std::string& m) const {
    throw InputError("cannot evaluate '" + s_ + "': " + m + " at position " + std::to_string(pos_ + 1));
  }
  void skip() {
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t')) ++pos_;
  }
  bool eat(char c) {
    skip();
    if (pos_ < s_.size() && s_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  double expr() {
    double v = term();
    for (;;) {
      if (eat('+')) v += term();
      else if (eat('-')) v -= term();
      else return v;
    }
  }
  double term() {
    double v = unary();
    for (;;) {
      if (eat('*')) v *= unary();
      else if (eat('/')) {
        const size_t at = pos_;
        const double d = unary();
        if (d == 0.0) {
          pos_ = at;
          error("division by zero");
        }
        v /= d;
      } else {
        return v;
      }
    }
  }
  double unary() {
    if (eat('-')) return -unary();
    if (eat('+')) return unary();
    return primary();
  }
  double primary() {
    skip();
    if (pos_ >= s_.size()) error("expected a number");
    if (eat('(')) {
      const double v = expr();
      if (!eat(')')) error("expected ')'");
      return v;
    }
    if (s_.compare(pos_, 4, "sqrt") == 0) {
      pos_ += 4;
      if (!eat('(')) error("expected '(' after sqrt");
      const size_t at = pos_;
      const double v = expr();
      if (!eat(')')) error("expected ')'");
      if (v < 0) {
        pos_ = at;
        error("sqrt of a negative number");
      }
      return std::sqrt(v);
    }
    if (s_.compare(pos_, 2, "pi") == 0) {
      pos_ += 2;
      return 3.14159265358979323846;
    }
    // decimal number: digits [. digits] [e[+-]digits]
    const size_t start = pos_;
    size_t p = pos_;
    bool digits = false;
    while (p < s_.size() && std::isdigit(static_cast<unsigned char>(s_[p]))) ++p, digits = true;
    if (p < s_.size() && s_[p] == '.') {
      ++p;
      while (p < s_.size() && std::isdigit(static_cast<unsigned char>(s_[p]))) ++p, digits = true;
    }
    if (!digits) error("expected a number, 'pi', 'sqrt(' or '('");
    if (p < s_.size() && (s_[p] == 'e' || s_[p] == 'E')) {
      size_t q = p + 1;
      if (q < s_.size() && (s_[q] == '+' || s_[q] == '-')) ++q;
      if (q < s_.size() && std::isdigit(static_cast<unsigned char>(s_[q]))) {
        while (q < s_.size() && std::isdigit(static_cast<unsigned char>(s_[q]))) ++q;
        p = q;
      }
    }
    double v = 0;
    const auto r = std::from_chars(s_.data() + start, s_.data() + p, v);
    if (r.ec == std::errc::result_out_of_range) error("number out of range");
    if (r.ec != std::errc() || r.ptr != s_.data() + p) error("bad number");
    pos_ = p;
    return v;
  }

  const std::string& s_;
  size_t pos_ = 0;
};

}  // namespace

double eval_number_expression(const std::string& text) { return ExprParser(text).parse(); }

// ------------------------------------------------------------------ writing

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool evaluates_to(const std::string& s, double v) {
  try {
    return same_bits(eval_number_expression(s), v);
  } catch (const InputError&) {
    return false;
  }
}

long long gcd_ll(long long a, long long b) {
  a = std::llabs(a), b = std::llabs(b);
  while (b) a %= b, std::swap(a, b);
  return a;
}

std::string fraction(long long p, long long q) {
  const long long g = gcd_ll(p, q);
  p /= g, q /= g;
  return q == 1 ? std::to_string(p) : std::to_string(p) + "/" + std::to_string(q);
}

json number_to_json(double v) {
  if (v == 0.0) return 0;
  if (std::isfinite(v) && std::abs(v) < 1e9 && v == std::round(v)) return static_cast<long long>(v);
  if (!std::isfinite(v) || std::abs(v) > 1e6) return v;
  static const int kDen[] = {2, 3, 4, 6, 8, 12};
  for (int q : kDen) {
    const double p = std::round(v * q);
    if (std::abs(p - v * q) > 1e-9) continue;
    const std::string s = fraction(static_cast<long long>(p), q);
    if (evaluates_to(s, v)) return s;
  }
  for (int root : {3, 2}) {
    const double r = v / std::sqrt(static_cast<double>(root));
    for (int q : {1, 2, 3, 4, 6, 12}) {
      const double pd = std::round(r * q);
      if (pd == 0 || std::abs(pd - r * q) > 1e-9) continue;
      long long p = static_cast<long long>(pd), qq = q;
      const long long g = gcd_ll(p, qq);
      p /= g, qq /= g;
      const std::string sq = "sqrt(" + std::to_string(root) + ")";
      std::string s = p == 1 ? sq : p == -1 ? "-" + sq : std::to_string(p) + "*" + sq;
      if (qq != 1) s += "/" + std::to_string(qq);
      if (evaluates_to(s, v)) return s;
    }
  }
  return v;
}

json vec_to_json(const Vec& v) { return json::array({number_to_json(v.x()), number_to_json(v.y())}); }

json iso_to_json(const Isometry& g) {
  json A = json::array({json::array({number_to_json(g.A(0, 0)), number_to_json(g.A(0, 1))}),
                        json::array({number_to_json(g.A(1, 0)), number_to_json(g.A(1, 1))})});
  return json{{"A", A}, {"t", vec_to_json(g.t)}};
}

}  // namespace

json group_to_json(const WallpaperGroup& G) {
  json j;
  j["iuc"] = G.iuc;
  j["conway"] = G.conway;
  j["paper_type"] = G.paper_type;
  j["description"] = G.description;
  j["topology"] = to_string(G.topology);
  json roles = json::array();
  for (const Role& r : G.roles) {
    json o{{"name", r.name}, {"kind", to_string(r.kind)}, {"order", r.order}};
    if (r.kind == RoleKind::Cone || r.kind == RoleKind::Corner || r.mark_index != -1) o["mark_index"] = r.mark_index;
    if (r.kind == RoleKind::BoundaryPoint || r.boundary_loop != -1) o["boundary_loop"] = r.boundary_loop;
    roles.push_back(o);
  }
  j["roles"] = roles;
  json tiles = json::array();
  for (const Tile& t : G.tiles) {
    json vs = json::array(), ss = json::array(), ps = json::array(), lat = json::array();
    for (const TileVertex& v : t.vertices) vs.push_back(json{{"role", v.role}, {"pos", vec_to_json(v.pos)}});
    for (const TileSide& s : t.sides) {
      json o{{"kind", to_string(s.kind)}, {"g", iso_to_json(s.g)}};
      if (s.kind == SideKind::Paired) o["twin"] = s.twin;
      ss.push_back(o);
    }
    for (const Pin& p : t.pins) {
      json d = json::array();
      for (const Vec& v : p.directions) d.push_back(vec_to_json(v));
      ps.push_back(json{{"role", p.role}, {"directions", d}});
    }
    for (const Vec& b : t.lattice) lat.push_back(vec_to_json(b));
    tiles.push_back(json{{"name", t.name}, {"vertices", vs}, {"sides", ss}, {"pins", ps}, {"lattice", lat}});
  }
  j["tiles"] = tiles;
  j["cut"] = json{{"path", G.cut.path}, {"loops", G.cut.loops}};
  j["moduli"] = G.moduli;
  j["shape_fix"] = to_string(G.shape_fix);
  j["point_group_order"] = G.point_group_order;
  return j;
}

// ------------------------------------------------------------------ reading

namespace {

class Reader {
public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void error(const std::string& path, const std::string& msg) const {
    throw ConfigError((source_.empty() ? "" : source_ + ": ") + (path.empty() ? "(top level)" : path) + ": " + msg);
  }

  static std::string key(const std::string& path, const char* k) { return path.empty() ? k : path + "." + k; }
  static std::string idx(const std::string& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

  void object(const json& o, const std::string& path, std::initializer_list<const char*> allowed) const {
    if (!o.is_object()) error(path, std::string("expected an object, got ") + o.type_name());
    for (auto it = o.begin(); it != o.end(); ++it) {
      bool ok = false;
      for (const char* a : allowed) ok |= it.key() == a;
      if (!ok) {
        std::string list;
        for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        error(key(path, it.key().c_str()), "unknown key (allowed here: " + list + ")");
      }
    }
  }
  const json& need(const json& o, const std::string& path, const char* k) const {
    auto it = o.find(k);
    if (it == o.end()) error(key(path, k), "missing required key");
    return *it;
  }
  const json* opt(const json& o, const char* k) const {
    auto it = o.find(k);
    return it == o.end() ? nullptr : &*it;
  }
  bool is_number_like(const json& v) const { return v.is_number() || v.is_string(); }
  double number(const json& v, const std::string& path) const {
    if (v.is_number()) {
      const double d = v.get<double>();
      if (!std::isfinite(d)) error(path, "number is not finite");
      return d;
    }
    if (v.is_string()) {
      try {
        return eval_number_expression(v.get<std::string>());
      } catch (const InputError& e) {
        error(path, e.what());
      }
    }
    error(path, std::string("expected a number or an expression string, got ") + v.type_name());
  }
  int integer(const json& v, const std::string& path) const {
    if (!v.is_number_integer()) error(path, std::string("expected an integer, got ") + v.type_name());
    const long long x = v.get<long long>();
    if (x < -1000000 || x > 1000000) error(path, "integer out of range");
    return static_cast<int>(x);
  }
  std::string string(const json& v, const std::string& path) const {
    if (!v.is_string()) error(path, std::string("expected a string, got ") + v.type_name());
    return v.get<std::string>();
  }
  const json& array(const json& v, const std::string& path, const char* what) const {
    if (!v.is_array()) error(path, std::string("expected ") + what + ", got " + v.type_name());
    return v;
  }
  Vec vec2(const json& v, const std::string& path) const {
    if (!v.is_array() || v.size() != 2 || !is_number_like(v[0]) || !is_number_like(v[1]))
      error(path, "expected an array of 2 numbers");
    return Vec(number(v[0], idx(path, 0)), number(v[1], idx(path, 1)));
  }
  Eigen::Matrix2d mat2(const json& v, const std::string& path) const {
    bool ok = v.is_array() && v.size() == 2;
    for (size_t r = 0; ok && r < 2; ++r) {
      ok = v[r].is_array() && v[r].size() == 2;
      for (size_t c = 0; ok && c < 2; ++c) ok = is_number_like(v[r][c]);
    }
    if (!ok) error(path, "expected 2x2 array of numbers");
    Eigen::Matrix2d A;
    for (size_t r = 0; r < 2; ++r)
      for (size_t c = 0; c < 2; ++c) A(r, c) = number(v[r][c], idx(idx(path, r), c));
    return A;
  }
  Isometry iso(const json& v, const std::string& path) const {
    object(v, path, {"A", "t"});
    Isometry g;
    g.A = mat2(need(v, path, "A"), key(path, "A"));
    g.t = vec2(need(v, path, "t"), key(path, "t"));
    return g;
  }
  template <class E, class F>
  E enumeration(const json& v, const std::string& path, F from_string) const {
    const std::string s = string(v, path);
    try {
      return from_string(s);
    } catch (const InputError& e) {
      error(path, e.what());
    }
  }

private:
  std::string source_;
};

}  // namespace

WallpaperGroup group_from_json(const json& j, const std::string& source) {
  const Reader R(source);
  using RR = Reader;
  WallpaperGroup G;
  R.object(j, "", {"iuc", "conway", "paper_type", "description", "topology", "roles", "tiles", "cut", "moduli",
                   "shape_fix", "point_group_order"});
  G.iuc = R.string(R.need(j, "", "iuc"), "iuc");
  G.conway = R.string(R.need(j, "", "conway"), "conway");
  if (const json* v = R.opt(j, "paper_type")) G.paper_type = R.integer(*v, "paper_type");
  if (const json* v = R.opt(j, "description")) G.description = R.string(*v, "description");
  G.topology = R.enumeration<SurfaceType>(R.need(j, "", "topology"), "topology", surface_type_from_string);

  const json& roles = R.array(R.need(j, "", "roles"), "roles", "an array of roles");
  for (size_t i = 0; i < roles.size(); ++i) {
    const std::string p = RR::idx("roles", i);
    const json& o = roles[i];
    R.object(o, p, {"name", "kind", "order", "mark_index", "boundary_loop"});
    Role r;
    r.name = R.string(R.need(o, p, "name"), RR::key(p, "name"));
    r.kind = R.enumeration<RoleKind>(R.need(o, p, "kind"), RR::key(p, "kind"), role_kind_from_string);
    if (const json* v = R.opt(o, "order")) r.order = R.integer(*v, RR::key(p, "order"));
    if (const json* v = R.opt(o, "mark_index")) r.mark_index = R.integer(*v, RR::key(p, "mark_index"));
    if (const json* v = R.opt(o, "boundary_loop")) r.boundary_loop = R.integer(*v, RR::key(p, "boundary_loop"));
    G.roles.push_back(r);
  }

  const json& tiles = R.array(R.need(j, "", "tiles"), "tiles", "an array of tiles");
  for (size_t ti = 0; ti < tiles.size(); ++ti) {
    const std::string p = RR::idx("tiles", ti);
    const json& o = tiles[ti];
    R.object(o, p, {"name", "vertices", "sides", "pins", "lattice"});
    Tile t;
    t.name = R.string(R.need(o, p, "name"), RR::key(p, "name"));
    const std::string pv = RR::key(p, "vertices");
    const json& vs = R.array(R.need(o, p, "vertices"), pv, "an array of vertices");
    for (size_t k = 0; k < vs.size(); ++k) {
      const std::string q = RR::idx(pv, k);
      R.object(vs[k], q, {"role", "pos"});
      TileVertex v;
      v.role = R.string(R.need(vs[k], q, "role"), RR::key(q, "role"));
      v.pos = R.vec2(R.need(vs[k], q, "pos"), RR::key(q, "pos"));
      t.vertices.push_back(v);
    }
    const std::string ps = RR::key(p, "sides");
    const json& ss = R.array(R.need(o, p, "sides"), ps, "an array of sides");
    for (size_t k = 0; k < ss.size(); ++k) {
      const std::string q = RR::idx(ps, k);
      R.object(ss[k], q, {"kind", "twin", "g"});
      TileSide s;
      s.kind = R.enumeration<SideKind>(R.need(ss[k], q, "kind"), RR::key(q, "kind"), side_kind_from_string);
      const json* tw = R.opt(ss[k], "twin");
      if (s.kind == SideKind::Paired) {
        s.twin = R.integer(R.need(ss[k], q, "twin"), RR::key(q, "twin"));
      } else if (tw) {
        R.error(RR::key(q, "twin"), "a mirror side has no twin");
      }
      s.g = R.iso(R.need(ss[k], q, "g"), RR::key(q, "g"));
      t.sides.push_back(s);
    }
    if (const json* pins = R.opt(o, "pins")) {
      const std::string pp = RR::key(p, "pins");
      R.array(*pins, pp, "an array of pins");
      for (size_t k = 0; k < pins->size(); ++k) {
        const std::string q = RR::idx(pp, k);
        const json& po = (*pins)[k];
        R.object(po, q, {"role", "directions"});
        Pin pin;
        pin.role = R.string(R.need(po, q, "role"), RR::key(q, "role"));
        const std::string qd = RR::key(q, "directions");
        const json& ds = R.array(R.need(po, q, "directions"), qd, "an array of 2-vectors");
        for (size_t m = 0; m < ds.size(); ++m) pin.directions.push_back(R.vec2(ds[m], RR::idx(qd, m)));
        t.pins.push_back(pin);
      }
    }
    if (const json* lat = R.opt(o, "lattice")) {
      const std::string pl = RR::key(p, "lattice");
      R.array(*lat, pl, "an array of 2 basis vectors");
      if (!lat->empty() && lat->size() != 2) R.error(pl, "expected an array of 2 basis vectors (or empty)");
      for (size_t m = 0; m < lat->size(); ++m) t.lattice.push_back(R.vec2((*lat)[m], RR::idx(pl, m)));
    }
    G.tiles.push_back(t);
  }

  const json& cut = R.need(j, "", "cut");
  R.object(cut, "cut", {"path", "loops"});
  const json& path = R.array(R.need(cut, "cut", "path"), "cut.path", "an array of role names");
  for (size_t k = 0; k < path.size(); ++k) G.cut.path.push_back(R.string(path[k], RR::idx("cut.path", k)));
  if (const json* v = R.opt(cut, "loops")) G.cut.loops = R.integer(*v, "cut.loops");

  G.moduli = R.integer(R.need(j, "", "moduli"), "moduli");
  G.shape_fix = R.enumeration<ShapeFix>(R.need(j, "", "shape_fix"), "shape_fix", shape_fix_from_string);
  G.point_group_order = R.integer(R.need(j, "", "point_group_order"), "point_group_order");
  return G;
}

WallpaperGroup load_group_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IOError(path + ": cannot open group file");
  std::stringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw IOError(path + ": read error");
  json j;
  try {
    j = json::parse(buf.str());
  } catch (const json::parse_error& e) {
    throw ConfigError(path + ": invalid JSON (byte " + std::to_string(e.byte) + "): " + e.what());
  }
  WallpaperGroup G = group_from_json(j, path);
  const GroupCheck c = verify_group(G);
  if (!c.ok) {
    std::string m;
    for (const std::string& f : c.failures) m += (m.empty() ? "" : "; ") + f;
    throw ConfigError(path + ": group " + G.conway + " (" + G.iuc + ") fails verification: " + m);
  }
  return G;
}

}  // namespace orb
