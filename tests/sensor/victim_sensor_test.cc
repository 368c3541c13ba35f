#include "sensor/victim_sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "sim/model.h"
#include "sim/mujoco_error.h"

namespace mjr::sensor {
namespace {

// A fixed camera at (0, 0, 1.1) looking along +x (S: x forward, y right, z down), a floor,
// and `extra` bodies. MuJoCo needs unique geom names, hence the "victim:N/" prefixes.
std::string SceneXml(const std::string& extra) {
  return R"(<mujoco><worldbody>
    <geom name="floor" type="plane" size="30 30 0.1"/>
    <camera name="cam" pos="0 0 1.1" xyaxes="0 -1 0 0 0 1"/>
)" + extra +
         "</worldbody></mujoco>";
}

// A standing victim at (x, y) facing -x: head centred at camera height.
std::string Standing(int id, double x, double y) {
  const std::string n = "victim:" + std::to_string(id);
  return "<body name=\"" + n + "\" pos=\"" + std::to_string(x) + " " + std::to_string(y) +
         " 0\">\n"
         "  <geom name=\"" +
         n +
         "/head\" type=\"sphere\" pos=\"0 0 1.1\" size=\"0.11\"/>\n"
         "  <geom name=\"" +
         n +
         "/chest\" type=\"box\" pos=\"0 0 0.78\" size=\"0.12 0.2 0.23\"/>\n"
         "  <geom name=\"" +
         n +
         "/pelvis\" type=\"box\" pos=\"0 0 0.45\" size=\"0.12 0.17 0.1\"/>\n"
         "  <geom name=\"" +
         n +
         "/thigh_left\" type=\"capsule\" fromto=\"0 0.09 0.4 0 0.09 0.2\" size=\"0.07\"/>\n"
         "  <geom name=\"" +
         n +
         "/calf_left\" type=\"capsule\" fromto=\"0 0.09 0.2 0 0.09 0.05\" size=\"0.06\"/>\n"
         "</body>\n";
}

struct Fixture {
  explicit Fixture(const std::string& extra, VictimSensorOptions c = {}, uint64_t seed = 1) {
    InstallMujocoErrorHandlers();
    model = LoadModelFromString(SceneXml(extra));
    data = MakeData(model.get());
    sensor =
        std::make_unique<VictimSensor>(model.get(), 0, std::vector<char>{}, "r1", c, Rng(seed));
  }
  VictimReport Cycle(double t = 0.8) {
    for (int p = 0; p < 4; ++p) sensor->ScanPhase(model.get(), data.get(), p);
    return sensor->FinishCycle(t);
  }
  MjModelPtr model;
  MjDataPtr data;
  std::unique_ptr<VictimSensor> sensor;
};

bool HasPart(const VictimReport& r, const std::string& name) {
  for (const auto& p : r.parts) {
    if (p.name == name) return true;
  }
  return false;
}

TEST(VictimSensorTest, PhasesFormThe21By21GridAt2Degrees) {
  VictimSensorOptions c;
  const size_t counts[4] = {121, 110, 100, 110};
  std::set<std::pair<long, long>> all;
  for (int p = 0; p < 4; ++p) {
    const auto angles = VictimSensor::PhaseAngles(c, p);
    EXPECT_EQ(angles.size(), counts[p]) << p;
    for (const auto& [yaw, pitch] : angles) {
      EXPECT_LE(std::abs(yaw), 20 + 1e-9);
      EXPECT_LE(std::abs(pitch), 20 + 1e-9);
      all.insert({std::lround(yaw * 10), std::lround(pitch * 10)});
    }
  }
  EXPECT_EQ(all.size(), 441u);  // 21 x 21 distinct directions, 2 degrees apart
  EXPECT_EQ(VictimSensor::PhaseAngles(c, 0).front(), std::make_pair(20.0, 20.0));
}

TEST(VictimSensorTest, VictimAt3mIsReportedWithItsHead) {
  Fixture f(Standing(1, 3, 0));
  const VictimReport r = f.Cycle();
  EXPECT_TRUE(HasPart(r, "Head"));
  EXPECT_TRUE(HasPart(r, "Chest"));
  for (const auto& p : r.parts) {
    if (p.name != "Head") continue;
    // Head centre in S is (3, 0, 0); noise std 0.05 * 3 = 0.15 per axis (5 sigma bound).
    EXPECT_NEAR(p.p_S.x(), 3, 0.75);
    EXPECT_NEAR(p.p_S.y(), 0, 0.75);
    EXPECT_NEAR(p.p_S.z(), 0, 0.75);
  }
}

// The fan pans 20 degrees between the first phase and the rest of the cycle: each part is
// located in the frame of the phase that first hit it, and carries that phase's pose and
// time, so X_WS(part) * p_S is the part's centre; the report-time pose would misplace it.
TEST(VictimSensorTest, PartsCarryThePoseOfThePhaseThatLocatedThem) {
  VictimSensorOptions c;
  c.sigma = 0;
  Fixture f(Standing(1, 3, 0), c);
  f.sensor->ScanPhase(f.model.get(), f.data.get(), 0, 0.2);
  const Eigen::Isometry3d first = f.sensor->SensorPose(f.data.get());
  // Turn the camera 20 degrees to the left (about the world z axis) for phases 1-3.
  const double a = 20 * M_PI / 180;
  Eigen::Quaterniond q0(f.model->cam_quat[0], f.model->cam_quat[1], f.model->cam_quat[2],
                        f.model->cam_quat[3]);
  const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ())) * q0;
  f.model->cam_quat[0] = q.w();
  f.model->cam_quat[1] = q.x();
  f.model->cam_quat[2] = q.y();
  f.model->cam_quat[3] = q.z();
  mj_forward(f.model.get(), f.data.get());
  for (int p = 1; p < 4; ++p) f.sensor->ScanPhase(f.model.get(), f.data.get(), p, 0.2 * (p + 1));
  const VictimReport r = f.sensor->FinishCycle(0.8);
  const Eigen::Isometry3d last = f.sensor->SensorPose(f.data.get());
  ASSERT_FALSE(r.parts.empty());
  // The victim 3 m ahead lies within 20 degrees of the first fan's centre: phase 0 (the
  // first, at t = 0.2) hits the head.
  bool head = false;
  for (const VictimPart& p : r.parts) {
    if (p.name != "Head") continue;
    head = true;
    EXPECT_DOUBLE_EQ(p.t_s, 0.2);
    EXPECT_TRUE(p.X_WS.isApprox(first));
    EXPECT_NEAR(((p.X_WS * p.p_S) - Eigen::Vector3d(3, 0, 1.1)).norm(), 0, 1e-9);
    // With the report-time pose the head would be 2 * 3.0 * sin(10 deg) = 1.04 m off.
    EXPECT_NEAR(((last * p.p_S) - Eigen::Vector3d(3, 0, 1.1)).norm(), 2 * 3.0 * std::sin(a / 2),
                1e-6);
  }
  EXPECT_TRUE(head);
  const auto j = ToJson(r);
  EXPECT_EQ(j["parts"][0]["t"], r.parts[0].t_s);
  EXPECT_EQ(j["parts"][0]["X_WS"]["p"].size(), 3u);
}

TEST(VictimSensorTest, VictimBehindAWallIsNotReported) {
  Fixture f(Standing(1, 3, 0) + R"(<geom name="wall" type="box" pos="1.5 0 1" size="0.05 3 2"/>)");
  const VictimReport r = f.Cycle();
  EXPECT_TRUE(r.parts.empty());
  EXPECT_EQ(ToSenMessage(r), "SEN {Time 0.8} {Type VictSensor} {Status NoVictims}");
}

TEST(VictimSensorTest, VictimBeyondRangeIsNotReported) {
  VictimSensorOptions c;
  c.range_m = 6;
  Fixture far(Standing(1, 7, 0), c);
  EXPECT_TRUE(far.Cycle().parts.empty());
  Fixture near(Standing(1, 5.5, 0), c);
  EXPECT_TRUE(HasPart(near.Cycle(), "Head"));
}

TEST(VictimSensorTest, LyingVictimIsReported) {
  // Lying on its back along y, 2.5 m ahead: the fan (pitch down to -20 deg) covers the floor
  // from 3 m out at camera height 1.1 m.
  const std::string lying = R"(<body name="victim:1" pos="3.2 0 0">
      <geom name="victim:1/head" type="sphere" pos="0 -0.8 0.11" size="0.11"/>
      <geom name="victim:1/chest" type="box" pos="0 -0.35 0.12" size="0.2 0.23 0.12"/>
      <geom name="victim:1/pelvis" type="box" pos="0 0 0.11" size="0.17 0.1 0.11"/>
      <geom name="victim:1/thigh_left" type="capsule" fromto="0.09 0.1 0.08 0.09 0.5 0.08" size="0.07"/>
    </body>)";
  Fixture f(lying);
  const VictimReport r = f.Cycle();
  EXPECT_FALSE(r.parts.empty());
  EXPECT_TRUE(HasPart(r, "Chest") || HasPart(r, "Pelvis") || HasPart(r, "Head"));
}

TEST(VictimSensorTest, NoiseStdIsFivePercentOfRange) {
  Fixture f(Standing(1, 3, 0));
  // Head centre at r = 3 m: per-axis std 0.15 m. 500 cycles x 3 axes.
  double sum2 = 0;
  int n = 0;
  for (int i = 0; i < 500; ++i) {
    const VictimReport r = f.Cycle();
    for (const auto& p : r.parts) {
      if (p.name != "Head") continue;
      const Eigen::Vector3d e = p.p_S - Eigen::Vector3d(3, 0, 0);
      sum2 += e.squaredNorm();
      n += 3;
    }
  }
  ASSERT_EQ(n, 1500);
  const double std = std::sqrt(sum2 / n);
  EXPECT_NEAR(std, 0.15, 0.015);
}

TEST(VictimSensorTest, LimbHalvesAreAveragedAndSidesKeptApart) {
  EXPECT_EQ(GenericPartName("upper_arm_left"), "Arm");
  EXPECT_EQ(GenericPartName("lower_arm_r"), "Arm");
  EXPECT_EQ(GenericPartName("thigh_right"), "Leg");
  EXPECT_EQ(GenericPartName("calf_l"), "Leg");
  EXPECT_EQ(GenericPartName("hand_left"), "Hand");
  EXPECT_EQ(GenericPartName("foot_r"), "Foot");
  EXPECT_EQ(GenericPartName("pelvis"), "Pelvis");
  EXPECT_EQ(GenericPartName("hair"), "Unknown");
  EXPECT_EQ(PartSide("thigh_left"), "left");
  EXPECT_EQ(PartSide("calf_r"), "right");
  EXPECT_EQ(PartSide("head"), "");
  // A leg seen from close up: thigh and calf are both hit, giving one "Leg" entry.
  VictimSensorOptions c;
  c.sigma = 0;  // exact centres: the average is the midpoint of the two geom centres
  InstallMujocoErrorHandlers();
  const std::string leg = R"(<body name="victim:1" pos="1.2 0 0">
      <geom name="victim:1/thigh_left" type="box" pos="0 0 1.2" size="0.1 0.3 0.2"/>
      <geom name="victim:1/calf_left" type="box" pos="0 0 0.8" size="0.1 0.3 0.2"/>
    </body>)";
  Fixture f(leg, c);
  const VictimReport r = f.Cycle();
  ASSERT_EQ(r.parts.size(), 1u);
  EXPECT_EQ(r.parts[0].name, "Leg");
  // Centres in S: (1.2, 0, -0.1) and (1.2, 0, 0.3) -> mean (1.2, 0, 0.1).
  EXPECT_NEAR(r.parts[0].p_S.x(), 1.2, 1e-9);
  EXPECT_NEAR(r.parts[0].p_S.z(), 0.1, 1e-9);
}

// Fraction of phases in which a small false-alarm volume whose front face is at d is
// reported; only the central ray of phase 1 hits it.
double FalseAlarmRate(double d, int trials, double* expected, double* se) {
  VictimSensorOptions c;
  const std::string box = "<body name=\"false_alarm:Head:1\" pos=\"" + std::to_string(d + 0.02) +
                          " 0 1.1\"><geom type=\"box\" size=\"0.02 0.02 0.02\"/></body>";
  Fixture f(box, c, 7);
  int reported = 0, hits = 0;
  for (int i = 0; i < trials; ++i) {
    f.sensor->ScanPhase(f.model.get(), f.data.get(), 0);
    for (const auto& t : f.sensor->last_false_alarms()) {
      ++hits;
      EXPECT_NEAR(t.distance_m, d, 1e-6);
      reported += t.reported;
    }
    f.sensor->FinishCycle(0);
  }
  EXPECT_EQ(hits, trials);
  // P(report) = P(|Z| > R / (3 d)) = erfc(R / (3 d sqrt 2)).
  const double p = std::erfc(c.range_m / (3 * d * std::sqrt(2.0)));
  *expected = p;
  *se = std::sqrt(p * (1 - p) / trials);
  return static_cast<double>(reported) / trials;
}

TEST(VictimSensorTest, FalseAlarmFrequenciesFollowTheFormula) {
  double p, se;
  const double half = FalseAlarmRate(3.0, 2000, &p, &se);  // d = R/2: p = 0.505
  EXPECT_NEAR(p, 0.505, 0.001);
  EXPECT_NEAR(half, p, 3 * se);
  const double sixth = FalseAlarmRate(1.0, 2000, &p, &se);  // d = R/6: p = 0.0455
  EXPECT_NEAR(p, 0.0455, 0.0001);
  EXPECT_NEAR(sixth, p, 3 * se);
}

TEST(VictimSensorTest, ReportedFalseAlarmCarriesItsTypeName) {
  Fixture f(
      R"(<body name="false_alarm:Hand:1" pos="3 0 1.1"><geom type="box" size="0.3 0.3 0.3"/></body>)");
  bool seen = false;
  for (int i = 0; i < 20 && !seen; ++i) seen = HasPart(f.Cycle(), "Hand");
  EXPECT_TRUE(seen);
}

TEST(VictimSensorTest, SedanQuirkIsOffByDefault) {
  const std::string car =
      R"(<body name="car:1" pos="3 2 0"><geom type="box" pos="0 0 0.7" size="2 0.9 0.7"/></body>)";
  Fixture off(car);
  EXPECT_FALSE(HasPart(off.Cycle(), "Head"));
  VictimSensorOptions c;
  c.sedan_as_head = true;
  Fixture on(car, c);
  const VictimReport r = on.Cycle();
  ASSERT_TRUE(HasPart(r, "Head"));
  // Exact body position in S: forward 3, right -2 (it is to the left), down 1.1.
  EXPECT_NEAR(r.parts[0].p_S.x(), 3, 1e-9);
  EXPECT_NEAR(r.parts[0].p_S.y(), -2, 1e-9);
  EXPECT_NEAR(r.parts[0].p_S.z(), 1.1, 1e-9);
}

TEST(VictimSensorTest, MessagesMatchUsarsimFormat) {
  VictimReport r;
  r.t_s = 12.4;
  r.sensor_name = "VictimSensor";
  r.parts = {{"Leg", {2.05, 0.33, 0.46}}, {"Head", {2.51, 0.44, 0.39}}};
  EXPECT_EQ(ToSenMessage(r),
            "SEN {Time 12.4} {Type VictSensor} {Name VictimSensor} {PartName Leg} "
            "{Location 2.05,0.33,0.46} {PartName Head} {Location 2.51,0.44,0.39}");
  VictimReport none;
  none.t_s = 3370.4606;
  EXPECT_EQ(ToSenMessage(none), "SEN {Time 3370.4606} {Type VictSensor} {Status NoVictims}");
  VictimSensorOptions c;
  c.range_m = 6;
  EXPECT_EQ(ToConfMessage(c),
            "CONF {Type VictSensor} {Name VictimSensor} {MaxRange 6} {HorizontalFOV 0.6981} "
            "{VerticalFOV 0.6981}");
  const auto j = ToJson(r);
  EXPECT_EQ(j["status"], "Victims");
  EXPECT_EQ(j["parts"][1]["name"], "Head");
  EXPECT_FALSE(j.contains("id"));  // no victim ids, no status of the victim
}

TEST(VictimSensorTest, ReportsOncePerFourPhases) {
  Fixture f(Standing(1, 3, 0));
  int outputs = 0;
  SensorBus bus;
  std::vector<VictimReport> reports;
  bus.Subscribe<VictimReport>(
      [&](const SensorStamp&, const VictimReport& r) { reports.push_back(r); });
  for (int i = 0; i < 8; ++i) {
    SensorOutputs out(bus, {0.2 * i, f.sensor->name(), f.sensor->kind(), f.sensor->robot()});
    f.sensor->Update(f.model.get(), f.data.get(), 0.2 * i, out);
    if (out.count() > 0) {
      ++outputs;
      EXPECT_EQ(i % 4, 3);
      EXPECT_EQ(ToSenMessage(reports.back()).rfind("SEN {Time ", 0), 0u);
      // The report carries the sensor's pose: S at the mount camera, x along its axis.
      EXPECT_TRUE(reports.back().X_WS.isApprox(f.sensor->SensorPose(f.data.get()), 1e-12));
    }
  }
  EXPECT_EQ(outputs, 2);
  EXPECT_EQ(reports.size(), 2u);
}

}  // namespace
}  // namespace mjr::sensor
