#pragma once
// A brute-force Monte Carlo path tracer for Lambertian rooms under a diffuse sky: the
// independent reference the radiosity engine is compared with (tests/gl/test_interreflection_mc).
//
// It deliberately shares nothing with the engine under test (only glm): its own ray/polygon
// intersection, its own sky luminance functions, ground, glazing optics and random numbers, and
// no caches, hemicubes or meshes. Light is gathered backwards from each sensor: cosine-weighted
// directions from the sensor, continued by cosine-weighted reflection at every Lambertian hit,
// until a path leaves through a window or opening and takes the luminance outside there.
//
// Frame: metres, +y up (the scene frame of dayflux, so that one room description serves both).
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/glm.hpp>

namespace mc {

inline constexpr double kPi = 3.14159265358979323846;

// ---- random numbers --------------------------------------------------------------------------

// xoshiro256** (Blackman & Vigna), seeded through splitmix64 so that small consecutive seeds
// give unrelated streams. A fixed seed makes every run of a test the same.
class Rng {
 public:
  explicit Rng(uint64_t seed) {
    for (uint64_t& word : s_) {
      seed += 0x9e3779b97f4a7c15ull;
      uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
      word = z ^ (z >> 31);
    }
  }
  uint64_t next() {
    const uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }
  // Uniform in [0, 1): the top 53 bits, so 1 itself never comes out.
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }

 private:
  static uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t s_[4];
};

// ---- outside: sky above the horizon, virtual ground below -------------------------------------

enum class SkyModel { Uniform, CieOvercast };

struct Outside {
  SkyModel sky = SkyModel::Uniform;
  double horizontal_illuminance = 10000;  // E_h of the unobstructed sky, lux (no sun)
  double ground_reflectance = 0.2;

  // cd/m2 towards unit direction d. Sky luminance normalised so the unobstructed horizontal
  // illuminance is E_h: uniform L = E_h / pi; Moon & Spencer L = Lz (1 + 2 sin(alt)) / 3 with
  // E_h = (7 pi / 9) Lz. The ground is a uniform Lambertian plane lit by that same sky: rho E_h / pi.
  double luminance(const glm::dvec3& d) const {
    const double eh = horizontal_illuminance;
    if (d.y < 0) return ground_reflectance * eh / kPi;
    if (sky == SkyModel::Uniform) return eh / kPi;
    const double zenith = 9 * eh / (7 * kPi);
    return zenith * (1 + 2 * d.y) / 3;
  }
};

// ---- glazing ---------------------------------------------------------------------------------

// One uncoated pane of index n and normal transmittance tn: Fresnel at both faces, absorption
// along the refracted path, incoherent multiple reflections inside, s and p averaged.
class Pane {
 public:
  Pane(double normal_transmittance, double ior) : n_(ior) {
    const double r0 = (n_ - 1) * (n_ - 1) / ((n_ + 1) * (n_ + 1));
    const double t = normal_transmittance;
    // At normal incidence T = (1 - r0)^2 tau / (1 - r0^2 tau^2): a quadratic in the internal
    // transmittance tau, r0^2 T tau^2 + (1 - r0)^2 tau - T = 0, whose positive root we want.
    const double a = r0 * r0 * t, b = (1 - r0) * (1 - r0);
    tau_normal_ = a > 0 ? (std::sqrt(b * b + 4 * a * t) - b) / (2 * a) : t / b;
  }
  double internalTransmittanceAtNormal() const { return tau_normal_; }

  // Transmittance for light meeting the pane at angle theta from its normal (either side: the
  // pane is symmetric).
  double operator()(double cos_theta) const {
    const double ci = std::fabs(cos_theta);
    if (ci <= 0) return 0;
    const double si2 = std::max(0.0, 1 - ci * ci);
    const double ct = std::sqrt(1 - si2 / (n_ * n_));
    const double rs = sq((ci - n_ * ct) / (ci + n_ * ct));
    const double rp = sq((ct - n_ * ci) / (ct + n_ * ci));
    const double tau = std::pow(tau_normal_, 1 / ct);
    return 0.5 * (slab(rs, tau) + slab(rp, tau));
  }

 private:
  static double sq(double x) { return x * x; }
  // Sum over the multiple passes: (1 - r)^2 tau (1 + r^2 tau^2 + r^4 tau^4 + ...).
  static double slab(double r, double tau) {
    const double d = 1 - r * r * tau * tau;
    return d > 0 ? (1 - r) * (1 - r) * tau / d : 0;
  }
  double n_;
  double tau_normal_ = 1;
};

// ---- geometry --------------------------------------------------------------------------------

enum class Kind {
  Lambertian,  // opaque, grey diffuse reflectance, light reflected from its front (or both sides)
  Luminous,    // Lambertian emitter of exitance M from its front, also reflecting like the above
  Window,      // transmits with an angular transmittance, reflects nothing
  Opening,     // a hole: transmittance 1
};

// The parallelogram origin + [0,1] u + [0,1] v; its front faces u x v (the convention of
// tests/scene_builder.h, so that a room is described once for both methods).
struct Quad {
  glm::dvec3 origin{0}, u{1, 0, 0}, v{0, 1, 0};
  Kind kind = Kind::Lambertian;
  double reflectance = 0;
  bool two_sided = false;
  double exitance = 0;       // Luminous: lm/m2 leaving the front
  const Pane* pane = nullptr;  // Window: null means a clear hole like an opening

  glm::dvec3 normal() const { return glm::normalize(glm::cross(u, v)); }
  double area() const { return glm::length(glm::cross(u, v)); }
};

struct Hit {
  double t = std::numeric_limits<double>::infinity();
  int quad = -1;
};

class Scene {
 public:
  int add(const Quad& q) {
    Prepared p;
    p.q = q;
    p.n = q.normal();
    p.d = glm::dot(p.n, q.origin);
    // Dual basis of (u, v) in the plane: dot(x - origin, du) and dot(x - origin, dv) are the
    // parallelogram coordinates of a point x of the plane, in [0, 1] inside.
    const double uu = glm::dot(q.u, q.u), uv = glm::dot(q.u, q.v), vv = glm::dot(q.v, q.v);
    const double det = uu * vv - uv * uv;
    p.du = (vv * q.u - uv * q.v) / det;
    p.dv = (uu * q.v - uv * q.u) / det;
    quads_.push_back(p);
    return int(quads_.size() - 1);
  }
  const Quad& quad(int i) const { return quads_[size_t(i)].q; }
  glm::dvec3 normal(int i) const { return quads_[size_t(i)].n; }
  size_t size() const { return quads_.size(); }

  // Nearest quad along o + t d, t > 0, other than `skip` (the surface the ray leaves: a planar
  // quad cannot be hit again by a ray leaving it, so no offset epsilon is needed).
  Hit intersect(const glm::dvec3& o, const glm::dvec3& d, int skip) const {
    Hit best;
    for (size_t i = 0; i < quads_.size(); ++i) {
      if (int(i) == skip) continue;
      const Prepared& p = quads_[i];
      const double denom = glm::dot(p.n, d);
      if (std::fabs(denom) < 1e-14) continue;
      const double t = (p.d - glm::dot(p.n, o)) / denom;
      if (!(t > 1e-12) || t >= best.t) continue;
      const glm::dvec3 rel = o + t * d - p.q.origin;
      const double a = glm::dot(rel, p.du), b = glm::dot(rel, p.dv);
      if (a < 0 || a > 1 || b < 0 || b > 1) continue;
      best.t = t;
      best.quad = int(i);
    }
    return best;
  }

  // A point uniformly distributed over the whole area of quad i.
  glm::dvec3 pointOn(int i, Rng& rng) const {
    const Quad& q = quads_[size_t(i)].q;
    return q.origin + rng.uniform() * q.u + rng.uniform() * q.v;
  }

 private:
  struct Prepared {
    Quad q;
    glm::dvec3 n{0}, du{0}, dv{0};
    double d = 0;
  };
  std::vector<Prepared> quads_;
};

// ---- the estimator ---------------------------------------------------------------------------

// A direction about unit n with density cos(theta) / pi.
inline glm::dvec3 cosineDirection(const glm::dvec3& n, Rng& rng) {
  // Orthonormal basis from one vector without a branch on a threshold (Duff et al. 2017).
  const double sign = std::copysign(1.0, n.z);
  const double a = -1 / (sign + n.z), b = n.x * n.y * a;
  const glm::dvec3 t1(1 + sign * n.x * n.x * a, sign * b, -sign * n.x);
  const glm::dvec3 t2(b, sign + n.y * n.y * a, -n.y);
  const double r2 = rng.uniform(), phi = 2 * kPi * rng.uniform();
  const double r = std::sqrt(r2);
  return r * std::cos(phi) * t1 + r * std::sin(phi) * t2 + std::sqrt(1 - r2) * n;
}

struct Options {
  int min_bounces = 3;  // reflections kept with full weight before Russian roulette may end a path
  int max_depth = 10000;  // a guard only: roulette ends paths long before
};

// Luminance arriving at o from direction d (o on quad `from`, or from = -1), one sample.
inline double radiance(const Scene& scene, const Outside& outside, glm::dvec3 o, glm::dvec3 d,
                       int from, Rng& rng, const Options& opt = {}) {
  double throughput = 1, sum = 0;
  int bounces = 0;
  for (int depth = 0; depth < opt.max_depth; ++depth) {
    const Hit h = scene.intersect(o, d, from);
    if (h.quad < 0) return sum + throughput * outside.luminance(d);
    const Quad& q = scene.quad(h.quad);
    const glm::dvec3 n = scene.normal(h.quad);
    const glm::dvec3 x = o + h.t * d;
    if (q.kind == Kind::Window || q.kind == Kind::Opening) {
      // Straight on through; the pane reflects nothing back (neither does the engine's glass).
      if (q.kind == Kind::Window && q.pane) throughput *= (*q.pane)(glm::dot(d, n));
      if (throughput <= 0) return sum;
      o = x;
      from = h.quad;
      continue;
    }
    const bool front = glm::dot(d, n) < 0;
    if (!front && !q.two_sided) return sum;  // the back of a one-sided surface: black
    if (front && q.kind == Kind::Luminous) sum += throughput * q.exitance / kPi;
    throughput *= q.reflectance;
    if (throughput <= 0) return sum;
    if (++bounces > opt.min_bounces) {
      // Russian roulette with survival probability = throughput (<= 1 here: reflectances and
      // transmittances are all <= 1); survivors carry weight 1, so the estimate stays unbiased.
      if (throughput < 1) {
        if (rng.uniform() >= throughput) return sum;
        throughput = 1;
      }
    }
    o = x;
    from = h.quad;
    d = cosineDirection(front ? n : -n, rng);
  }
  return sum;
}

struct Estimate {
  double mean = 0;            // lux
  double standard_error = 0;  // lux, of the mean
  long samples = 0;
  double relativeError() const { return mean != 0 ? standard_error / std::fabs(mean) : 0; }
};

// Running mean and variance of the per-path illuminance samples pi L (Welford, so a million
// samples of similar size lose no digits).
class Accumulator {
 public:
  void add(double x) {
    ++n_;
    const double delta = x - mean_;
    mean_ += delta / double(n_);
    m2_ += delta * (x - mean_);
  }
  Estimate estimate() const {
    Estimate e;
    e.mean = mean_;
    e.samples = n_;
    e.standard_error = n_ > 1 ? std::sqrt(m2_ / double(n_ - 1) / double(n_)) : 0;
    return e;
  }

 private:
  long n_ = 0;
  double mean_ = 0, m2_ = 0;
};

// Illuminance at point p on a plane of unit normal n: with cosine-weighted directions the
// integral of L cos over the hemisphere is pi times the mean of L.
inline Estimate illuminance(const Scene& scene, const Outside& outside, const glm::dvec3& p,
                            const glm::dvec3& n, long paths, uint64_t seed,
                            const Options& opt = {}) {
  Rng rng(seed);
  Accumulator acc;
  for (long i = 0; i < paths; ++i) {
    acc.add(kPi * radiance(scene, outside, p, cosineDirection(n, rng), -1, rng, opt));
  }
  return acc.estimate();
}

// Area-average irradiance over all opaque quads (front sides), each sample a uniform point on
// that total area with one path: the quantity closed-enclosure energy balance fixes exactly.
inline Estimate averageIrradiance(const Scene& scene, const Outside& outside, long paths,
                                  uint64_t seed, const Options& opt = {}) {
  std::vector<double> cumulative;
  std::vector<int> index;
  double total = 0;
  for (size_t i = 0; i < scene.size(); ++i) {
    const Kind k = scene.quad(int(i)).kind;
    if (k != Kind::Lambertian && k != Kind::Luminous) continue;
    total += scene.quad(int(i)).area();
    cumulative.push_back(total);
    index.push_back(int(i));
  }
  Rng rng(seed);
  Accumulator acc;
  for (long s = 0; s < paths && total > 0; ++s) {
    const double pick = rng.uniform() * total;
    size_t k = 0;
    while (k + 1 < cumulative.size() && cumulative[k] <= pick) ++k;
    const int q = index[k];
    const glm::dvec3 p = scene.pointOn(q, rng);
    const glm::dvec3 n = scene.normal(q);
    acc.add(kPi * radiance(scene, outside, p, cosineDirection(n, rng), q, rng, opt));
  }
  return acc.estimate();
}

}  // namespace mc
