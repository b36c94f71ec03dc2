#include "sim/integrators/event_locator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace ff {

namespace {

// One event function: a satellite (other < 0) or a pair.
struct Candidate {
  RunStatus status;
  int satellite;
  int other;
};

// Illinois iterations before giving up; each at least halves the bracket every few iterations
// (the forced bisection below), so 200 is far more than the 60-odd halvings of a double.
constexpr int kMaxIterations = 200;

double g_of(const Candidate& c, const FormationState& s, double min_separation_squared) {
  const Vec3& r = s.r[c.satellite];
  switch (c.status) {
    case RunStatus::impact: return r.squaredNorm() - 1.0;
    case RunStatus::collision: return (r - s.r[c.other]).squaredNorm() - min_separation_squared;
    default: return 1.0 / r.norm() - 0.5 * s.v[c.satellite].squaredNorm();  // hyperbolic: minus the energy
  }
}

// d/dt of the distance events' g: 2 dr . dv.
double dg_of(const Candidate& c, const FormationState& s) {
  if (c.status == RunStatus::impact) return 2.0 * s.r[c.satellite].dot(s.v[c.satellite]);
  return 2.0 * (s.r[c.satellite] - s.r[c.other]).dot(s.v[c.satellite] - s.v[c.other]);
}

// The distance behind a distance event (|r_k| or |r_j - r_k|), and the speed at which it can change.
double distance_of(const Candidate& c, const FormationState& s) {
  if (c.status == RunStatus::impact) return s.r[c.satellite].norm();
  return (s.r[c.satellite] - s.r[c.other]).norm();
}
double speed_of(const Candidate& c, const FormationState& s) {
  if (c.status == RunStatus::impact) return s.v[c.satellite].norm();
  return (s.v[c.satellite] - s.v[c.other]).norm();
}

// Shrinks [a, b] with f(a) > 0 >= f(b) to a width of at most `width` (Illinois: the false
// position, with the function value of an end that stays twice in a row halved; a bisection
// whenever the bracket has not halved in three iterations). Returns the final lower end a.
template <typename F>
double illinois(const F& f, double a, double fa, double b, double fb, double width) {
  int stale = 0;  // +1: a stayed in the last iteration, -1: b stayed
  double reference = b - a;
  int since_halved = 0;
  for (int iteration = 0; iteration < kMaxIterations && b - a > width; ++iteration) {
    double c = since_halved >= 3 ? 0.5 * (a + b) : b - fb * (b - a) / (fb - fa);
    if (!(c > a && c < b)) c = 0.5 * (a + b);
    if (!(c > a && c < b)) break;  // a and b are adjacent doubles
    const double fc = f(c);
    if (fc > 0.0) {
      a = c;
      fa = fc;
      if (stale == -1) fb *= 0.5;
      stale = -1;
    } else {
      b = c;
      fb = fc;
      if (stale == 1) fa *= 0.5;
      stale = 1;
    }
    if (b - a <= 0.5 * reference) {
      reference = b - a;
      since_halved = 0;
    } else {
      ++since_halved;
    }
  }
  return a;
}

}  // namespace

EventLocator::EventLocator(const EventSettings& settings)
    : settings_(settings), min_separation_squared_(settings.min_separation * settings.min_separation) {
  if (!(settings.min_separation >= 0.0) || !std::isfinite(settings.min_separation))
    throw std::invalid_argument("events: min_separation must be finite and >= 0");
}

std::optional<LocatedEvent> EventLocator::locate(const FormationState& s0, const FormationState& s1,
                                                 const StepSolution& dense) const {
  const std::size_t n = s0.size();
  const double t0 = s0.t_tu, t1 = s1.t_tu;
  const double h = t1 - t0;
  if (!(h > 0.0)) return std::nullopt;
  // Below kTimeTolerance_tu where the times allow it, else a few units of their last place.
  const double width =
      std::max(kTimeTolerance_tu, 4.0 * std::numeric_limits<double>::epsilon() * std::max(std::abs(t0), std::abs(t1)));
  FormationState at;
  const auto state_at = [&](double t) -> const FormationState& {
    dense(t, at);
    return at;
  };

  std::optional<LocatedEvent> earliest;
  double limit = t1;  // only events before the earliest found so far matter
  const auto consider = [&](const Candidate& c) {
    const double g0 = g_of(c, s0, min_separation_squared_);
    if (!(g0 > 0.0)) return;  // already on the wrong side at the start: reported with the step before
    const bool distance = c.status != RunStatus::hyperbolic;
    double upper = 0.0, g_upper = 1.0;
    const double g1 = g_of(c, s1, min_separation_squared_);
    if (!(g1 > 0.0)) {
      upper = t1;
      g_upper = g1;
    } else if (distance && dg_of(c, s0) < 0.0 && dg_of(c, s1) > 0.0) {
      const double threshold = c.status == RunStatus::impact ? 1.0 : settings_.min_separation;
      const double bound =
          0.5 * (distance_of(c, s0) + distance_of(c, s1) - 2.0 * std::max(speed_of(c, s0), speed_of(c, s1)) * h);
      if (bound > threshold) return;
      // The minimum of the distance inside the step: the root of g' (negative before it).
      const double t_min =
          illinois([&](double t) { return -dg_of(c, state_at(t)); }, t0, -dg_of(c, s0), t1, -dg_of(c, s1), width);
      const double g_min = g_of(c, state_at(t_min), min_separation_squared_);
      if (g_min > 0.0) return;
      upper = t_min;
      g_upper = g_min;
    } else {
      return;
    }
    if (upper > limit) {
      // Evaluate at the earlier limit: only a crossing before it can be the earliest event.
      const double g_limit = g_of(c, state_at(limit), min_separation_squared_);
      if (g_limit > 0.0) return;
      upper = limit;
      g_upper = g_limit;
    }
    const double t_event = illinois([&](double t) { return g_of(c, state_at(t), min_separation_squared_); }, t0, g0,
                                    upper, g_upper, width);
    if (earliest && t_event >= earliest->event.t_tu) return;
    LocatedEvent e;
    e.event.status = c.status;
    e.event.t_tu = t_event;
    e.event.satellite = c.satellite;
    e.event.other = c.other;
    if (t_event == t0) e.state = s0;
    else dense(t_event, e.state);
    if (c.status == RunStatus::collision) e.event.distance = (e.state.r[c.satellite] - e.state.r[c.other]).norm();
    earliest = std::move(e);
    limit = std::min(limit, upper);
  };
  for (std::size_t k = 0; k < n; ++k) consider({RunStatus::impact, static_cast<int>(k), -1});
  if (settings_.min_separation > 0.0)
    for (std::size_t j = 0; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k)
        consider({RunStatus::collision, static_cast<int>(j), static_cast<int>(k)});
  for (std::size_t k = 0; k < n; ++k) consider({RunStatus::hyperbolic, static_cast<int>(k), -1});
  return earliest;
}

std::optional<LocatedEvent> EventLocator::check(const FormationState& s) const {
  std::vector<Candidate> candidates;
  for (std::size_t k = 0; k < s.size(); ++k) candidates.push_back({RunStatus::impact, static_cast<int>(k), -1});
  if (settings_.min_separation > 0.0)
    for (std::size_t j = 0; j < s.size(); ++j)
      for (std::size_t k = j + 1; k < s.size(); ++k)
        candidates.push_back({RunStatus::collision, static_cast<int>(j), static_cast<int>(k)});
  for (std::size_t k = 0; k < s.size(); ++k) candidates.push_back({RunStatus::hyperbolic, static_cast<int>(k), -1});
  for (const Candidate& c : candidates) {
    if (g_of(c, s, min_separation_squared_) > 0.0) continue;
    LocatedEvent e{{c.status, s.t_tu, c.satellite, c.other, 0.0}, s};
    if (c.status == RunStatus::collision) e.event.distance = (s.r[c.satellite] - s.r[c.other]).norm();
    return e;
  }
  return std::nullopt;
}

void save_event(StateWriter& out, const std::optional<LocatedEvent>& event) {
  out.flag(event.has_value());
  if (!event) return;
  out.u64(static_cast<std::uint64_t>(event->event.status));
  out.f64(event->event.t_tu);
  out.i64(event->event.satellite);
  out.i64(event->event.other);
  out.f64(event->event.distance);
  out.state(event->state);
}

void load_event(StateReader& in, std::optional<LocatedEvent>& event, std::size_t satellites) {
  event.reset();
  if (!in.flag()) return;
  LocatedEvent e;
  const std::uint64_t status = in.u64();
  if (status != static_cast<std::uint64_t>(RunStatus::impact) &&
      status != static_cast<std::uint64_t>(RunStatus::collision) &&
      status != static_cast<std::uint64_t>(RunStatus::hyperbolic))
    throw StateFormatError("checkpoint: bad event");
  e.event.status = static_cast<RunStatus>(status);
  e.event.t_tu = in.f64();
  const std::int64_t a = in.i64(), b = in.i64();
  const auto valid = [satellites](std::int64_t k) { return k >= -1 && k < static_cast<std::int64_t>(satellites); };
  if (!valid(a) || !valid(b)) throw StateFormatError("checkpoint: bad event satellite");
  e.event.satellite = static_cast<int>(a);
  e.event.other = static_cast<int>(b);
  e.event.distance = in.f64();
  in.state(e.state, satellites);
  event = std::move(e);
}

}  // namespace ff
