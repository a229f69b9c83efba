// `model:` (docs/SCENARIO.md, docs/POINT_MASS.md): what each point-mass law assumes is refused up front,
// naming the key and its line (counted by hand below: line 1 is the first line of each literal).
#include <catch2/catch.hpp>

#include "scenario_error.hpp"

#include <string>

#include "swarmsim/scenario/load.hpp"

using namespace swarmsim;

namespace {

const char* const kFile = "pm.yaml";

void require_error(const std::string& yaml, const std::string& key, int line, const std::string& reason) {
  swarmsim::test::require_scenario_error(yaml, kFile, key, line, {reason});
}

// A valid two-agent 1D (3.45) scenario: lines 1-10, the model on line 3.
std::string clf_1d(const std::string& model = "{plant: single_integrator, law: clf, dim: 1}", const std::string& d1 = "",
                   const std::string& d2 = "", const std::string& start2 = "[-1, 0, 0]") {
  return "name: t\n"
         "duration: 1\n"
         "model: " + model + "\n"
         "drones:\n"
         "  - id: 1\n"
         "    reference: [0.5, 0, 0]\n"
         "    start: {position: [1, 0, 0]}\n" + d1 +
         "  - id: 2\n"
         "    reference: [-0.5, 0, 0]\n"
         "    start: {position: " + start2 + "}\n" + d2;
}

}  // namespace

TEST_CASE("model: a valid point-mass scenario loads and writes its model back", "[scenario][point_mass]") {
  const Scenario s = load_scenario_string(clf_1d(), kFile);
  CHECK(s.model.plant == PlantModel::single_integrator);
  CHECK(s.model.law == PointLaw::clf);
  CHECK(s.model.dim == 1);
  const std::string text = scenario_to_yaml(s);
  CHECK(text.find("model: {plant: single_integrator, law: clf, dim: 1") != std::string::npos);
  // A quadcopter scenario's text has no model line: its scenario as run stays as it was.
  Scenario q = s;
  q.model = PointMassModel{};
  CHECK(scenario_to_yaml(q).find("model:") == std::string::npos);
}

TEST_CASE("model: what the laws cannot take is refused with its key and line", "[scenario][point_mass]") {
  require_error(clf_1d("{plant: single_integrator, dim: 2}"), "model.dim", 3, "1D");
  require_error(clf_1d("{plant: double_integrator, law: apf}"), "model.law", 3, "(3.63)");
  require_error(clf_1d("{plant: quadcopter, dim: 2}"), "model.dim", 3, "only for a point mass");
  require_error(clf_1d("{plant: rocket}"), "model.plant", 3, "rocket");
  require_error(clf_1d("{plant: single_integrator, dim: 1, reference_velocity: [1, 0, 0]}"), "model.reference_velocity", 3,
                "constant reference");
  require_error(clf_1d("{plant: single_integrator, dim: 1}", "    reference_wave: {amplitude: [0.1, 0, 0]}\n"),
                "drones[0].reference_wave", 8, "constant reference");
  require_error(clf_1d("{plant: single_integrator, dim: 1}", "    gains: {k_avoid: 1}\n"), "drones[1].gains.k_avoid", 9,
                "one gain of every pair");
  require_error(clf_1d("{plant: single_integrator, dim: 1}", "", "", "[-1, 0.2, 0]"), "drones[1].start.position", 10,
                "first 1 axes of F");
  require_error(clf_1d("{plant: double_integrator, dim: 2}", "", "", "[-1, 0, -0.3]"), "drones[1].start.position", 10,
                "first 2 axes of F");
  require_error("name: t\nduration: 1\nmodel: {plant: single_integrator, dim: 1}\ndrones:\n  - id: 1\n    reference: [0.5, 0, 0]\n"
                "    start: {position: [1, 0, 0]}\n  - id: 2\n    kind: virtual\n    reference: [-0.5, 0, 0]\n",
                "drones[1].kind", 9, "no virtual drones");
  // apf: references that meet under their waves
  require_error(clf_1d("{plant: single_integrator, law: apf, dim: 1, reference_frequency: 1}",
                       "    reference_wave: {amplitude: [0.6, 0, 0]}\n", "    reference_wave: {amplitude: [-0.6, 0, 0]}\n"),
                "drones[1].reference_wave", 12, "meet");
  // a quadcopter takes no reference wave
  require_error(clf_1d("{plant: quadcopter}", "    reference_wave: {amplitude: [0.1, 0, 0]}\n"), "drones[0].reference_wave", 8,
                "only for a point mass");
}

TEST_CASE("model: what only a quadcopter uses is refused for a point mass, not ignored", "[scenario][point_mass]") {
  // Each on its own line 11, after the ten lines of clf_1d().
  const std::string pm = clf_1d("{plant: double_integrator, law: clf, dim: 2}");
  require_error(pm + "gusts: {force_sigma: 0.02, correlation_time: 1}\n", "gusts", 11, "a point mass has none");
  require_error(pm + "motors: {time_constant: 0.03}\n", "motors", 11, "a point mass has none");
  require_error(pm + "takeoff: {hold: 0}\n", "takeoff", 11, "no ground");
  require_error(pm + "law: {saturation: {f_min: 0.0261, f_max: 1.3066, tilt_max: 0.5}}\n", "law.saturation", 11,
                "a point mass has neither");
  require_error(pm + "law: {repulsion: bodies}\ncollision_radius: 0.05\n", "law.repulsion", 11, "repel on d_ij");
  // law.repulsion: centres is what the point-mass laws do: accepted
  CHECK(load_scenario_string(pm + "law: {repulsion: centres}\n", kFile).model.dim == 2);
}

TEST_CASE("model: a reference velocity beyond the point mass's dim is refused", "[scenario][point_mass]") {
  require_error(clf_1d("{plant: single_integrator, law: apf, dim: 1, reference_velocity: [2, 0.5, 0]}"),
                "model.reference_velocity", 3, "its y component must be 0");
  require_error(clf_1d("{plant: single_integrator, law: apf, dim: 1, reference_velocity: [2, 0, -1]}"),
                "model.reference_velocity", 3, "its z component must be 0");
  CHECK(load_scenario_string(clf_1d("{plant: single_integrator, law: apf, dim: 1, reference_velocity: [2, 0, 0]}"), kFile)
            .model.reference_velocity_F.x() == 2.0);
}
