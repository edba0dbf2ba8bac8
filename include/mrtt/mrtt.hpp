#pragma once
/// Umbrella header: everything a user of the library needs.

#include "mrtt/assign/assignment.hpp"
#include "mrtt/assign/greedy.hpp"
#include "mrtt/assign/instance.hpp"
#include "mrtt/assign/random_instance.hpp"
#include "mrtt/assign/solve.hpp"
#include "mrtt/error.hpp"
#include "mrtt/estimation/ekf.hpp"
#include "mrtt/io/instance_json.hpp"
#include "mrtt/io/output_file.hpp"
#include "mrtt/model/robot.hpp"
#include "mrtt/model/sensor.hpp"
#include "mrtt/model/target_motion.hpp"
#include "mrtt/quality/metric.hpp"
#include "mrtt/quality/quality_table.hpp"
#include "mrtt/quality/team_quality.hpp"
