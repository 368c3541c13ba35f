#include "sim/path.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mjr {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kPositionEps = 1e-9;  // metres: "already there"
constexpr double kAngleEps = 1e-12;    // radians: "already aligned"

std::string Str(double v) { return std::to_string(v); }

}  // namespace

double WrapAngle(double rad) {
  double a = std::fmod(rad + M_PI, 2.0 * M_PI);
  if (a < 0) a += 2.0 * M_PI;
  a -= M_PI;
  return a == -M_PI ? M_PI : a;
}

void PathSpec::Validate() const {
  if (!(turn_rate_deg_s > 0) || !std::isfinite(turn_rate_deg_s)) {
    throw std::invalid_argument("turn_rate_deg_s (" + Str(turn_rate_deg_s) +
                                ") must be a positive number");
  }
  bool moves = false;
  for (size_t i = 0; i < waypoints.size(); ++i) {
    const Waypoint& w = waypoints[i];
    const std::string at = "waypoint " + std::to_string(i) + ": ";
    if (!std::isfinite(w.x_m) || !std::isfinite(w.y_m)) {
      throw std::invalid_argument(at + "position (" + Str(w.x_m) + ", " + Str(w.y_m) +
                                  ") must be finite");
    }
    if (!(w.speed_mps > 0) || !std::isfinite(w.speed_mps)) {
      throw std::invalid_argument(at + "speed_mps (" + Str(w.speed_mps) + ") must be > 0");
    }
    if (!(w.dwell_s >= 0) || !std::isfinite(w.dwell_s)) {
      throw std::invalid_argument(at + "dwell_s (" + Str(w.dwell_s) + ") must be >= 0");
    }
    if (w.heading_deg && !std::isfinite(*w.heading_deg)) {
      throw std::invalid_argument(at + "heading_deg must be finite");
    }
    if (w.dwell_s > 0) moves = true;
    if (i > 0 && (w.x_m != waypoints[i - 1].x_m || w.y_m != waypoints[i - 1].y_m)) {
      moves = true;
    }
  }
  if (loop && waypoints.size() > 1 &&
      (waypoints.front().x_m != waypoints.back().x_m ||
       waypoints.front().y_m != waypoints.back().y_m)) {
    moves = true;
  }
  if (loop && !waypoints.empty() && !moves) {
    throw std::invalid_argument(
        "a looping path needs two distinct waypoints or a positive dwell_s (it would take "
        "no time)");
  }
}

PathFollower::PathFollower(PathSpec spec, PlanarPose start) : spec_(std::move(spec)), pose_(start) {
  spec_.Validate();
  if (spec_.waypoints.empty()) phase_ = Phase::kDone;
}

bool PathFollower::TurnTo(double yaw, double* time_s) {
  const double diff = WrapAngle(yaw - pose_.yaw_rad);
  if (std::abs(diff) <= kAngleEps) {
    pose_.yaw_rad = WrapAngle(yaw);
    return true;
  }
  const double rate = spec_.turn_rate_deg_s * kDegToRad;
  const double needed = std::abs(diff) / rate;
  if (needed <= *time_s) {
    pose_.yaw_rad = WrapAngle(yaw);
    *time_s -= needed;
    return true;
  }
  pose_.yaw_rad = WrapAngle(pose_.yaw_rad + std::copysign(rate * *time_s, diff));
  *time_s = 0;
  return false;
}

std::vector<int> PathFollower::Step(double dt_s) {
  std::vector<int> reached;
  double left = dt_s;
  // Each pass either consumes time or advances the phase; a loop that takes no time is
  // refused by Validate(), and the guard below catches anything else.
  int idle_passes = 0;
  while (phase_ != Phase::kDone && (left > 0 || phase_ != Phase::kDwell)) {
    if (++idle_passes > 8 * static_cast<int>(spec_.waypoints.size()) + 8) break;
    const Waypoint& w = spec_.waypoints[target_];
    const double dx = w.x_m - pose_.x_m, dy = w.y_m - pose_.y_m;
    const double dist = std::hypot(dx, dy);
    switch (phase_) {
      case Phase::kTurnToward:
        // Turn in place to face the waypoint (nothing to do when already there).
        if (dist <= kPositionEps) {
          phase_ = Phase::kDrive;
        } else if (TurnTo(std::atan2(dy, dx), &left)) {
          phase_ = Phase::kDrive;
        }
        break;
      case Phase::kDrive: {
        // Drive straight; snap onto the waypoint when it is reached within this step.
        const double needed = dist / w.speed_mps;
        if (needed <= left) {
          pose_.x_m = w.x_m;
          pose_.y_m = w.y_m;
          distance_m_ += dist;
          left -= needed;
          reached.push_back(target_);
          phase_ = Phase::kTurnToHeading;
        } else {
          const double s = w.speed_mps * left;
          pose_.x_m += dx / dist * s;
          pose_.y_m += dy / dist * s;
          distance_m_ += s;
          left = 0;
        }
        break;
      }
      case Phase::kTurnToHeading:
        if (!w.heading_deg || TurnTo(*w.heading_deg * kDegToRad, &left)) {
          phase_ = Phase::kDwell;
          dwell_left_s_ = w.dwell_s;
        }
        break;
      case Phase::kDwell:
        if (dwell_left_s_ <= left) {
          left -= dwell_left_s_;
          dwell_left_s_ = 0;
          ++target_;
          if (target_ == static_cast<int>(spec_.waypoints.size())) {
            if (spec_.loop) {
              target_ = 0;
            } else {
              target_ = static_cast<int>(spec_.waypoints.size()) - 1;
              phase_ = Phase::kDone;
              break;
            }
          }
          phase_ = Phase::kTurnToward;
        } else {
          dwell_left_s_ -= left;
          left = 0;
        }
        break;
      case Phase::kDone:
        break;
    }
    if (left <= 0 && phase_ != Phase::kDwell) break;
  }
  return reached;
}

void PanTiltSchedule::Validate() const {
  for (size_t i = 0; i < keys.size(); ++i) {
    const PanTiltKey& k = keys[i];
    const std::string at = "pan_tilt key " + std::to_string(i) + ": ";
    if (!std::isfinite(k.t_s) || !std::isfinite(k.pan_deg) || !std::isfinite(k.tilt_deg)) {
      throw std::invalid_argument(at + "values must be finite");
    }
    if (k.tilt_deg < -89 || k.tilt_deg > 89) {
      throw std::invalid_argument(at + "tilt_deg (" + Str(k.tilt_deg) +
                                  ") must be within [-89, 89]");
    }
    if (i > 0 && !(k.t_s > keys[i - 1].t_s)) {
      throw std::invalid_argument(at + "t_s (" + Str(k.t_s) +
                                  ") must be greater than the previous key's");
    }
  }
  if (repeat_s) {
    if (!(*repeat_s > 0) || !std::isfinite(*repeat_s)) {
      throw std::invalid_argument("pan_tilt repeat_s (" + Str(*repeat_s) + ") must be > 0");
    }
    if (!keys.empty() && keys.back().t_s - keys.front().t_s > *repeat_s) {
      throw std::invalid_argument("pan_tilt repeat_s (" + Str(*repeat_s) +
                                  ") is shorter than the span of its keys");
    }
  }
}

std::pair<double, double> PanTiltSchedule::At(double t_s) const {
  if (keys.empty()) return {0.0, 0.0};
  double t = t_s;
  const double t0 = keys.front().t_s;
  if (repeat_s && t > t0) {
    t = t0 + std::fmod(t - t0, *repeat_s);
    // Between the last key and the end of the period, blend back to the first key.
    const double t_last = keys.back().t_s;
    if (t > t_last && t_last < t0 + *repeat_s) {
      const double span = t0 + *repeat_s - t_last;
      const double a = (t - t_last) / span;
      return {keys.back().pan_deg + a * (keys.front().pan_deg - keys.back().pan_deg),
              keys.back().tilt_deg + a * (keys.front().tilt_deg - keys.back().tilt_deg)};
    }
  }
  if (t <= t0) return {keys.front().pan_deg, keys.front().tilt_deg};
  for (size_t i = 1; i < keys.size(); ++i) {
    if (t <= keys[i].t_s) {
      const PanTiltKey& a = keys[i - 1];
      const PanTiltKey& b = keys[i];
      const double s = (t - a.t_s) / (b.t_s - a.t_s);
      return {a.pan_deg + s * (b.pan_deg - a.pan_deg), a.tilt_deg + s * (b.tilt_deg - a.tilt_deg)};
    }
  }
  return {keys.back().pan_deg, keys.back().tilt_deg};
}

}  // namespace mjr
