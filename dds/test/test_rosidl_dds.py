#!/usr/bin/env python3
"""The DDS IDL against the rosidl definitions (dds/rosidl_dds.py): the standard types' hand-written
IDL (dds/idl) against their .msg text (dds/test/rosidl_msg), mrtt's generated IDL against its one
source (ros2/mrtt_msgs/msg), and the check itself against IDL that differs.

Usage: test_rosidl_dds.py SOURCE_DIR GENERATED_IDL_DIR
"""

import pathlib
import shutil
import sys
import tempfile
import unittest

SOURCE = pathlib.Path(sys.argv.pop(1))
GENERATED = pathlib.Path(sys.argv.pop(1))
sys.path.insert(0, str(SOURCE / "dds"))
import rosidl_dds  # noqa: E402

STANDARD_MSG = SOURCE / "dds/test/rosidl_msg"
STANDARD_IDL = SOURCE / "dds/idl"


class RosidlLayout(unittest.TestCase):
    def test_standard_types_match_their_rosidl_definitions(self):
        self.assertEqual(rosidl_dds.check(STANDARD_MSG, STANDARD_IDL), [])
        covered = sorted(p.relative_to(STANDARD_MSG).with_suffix("") for p in STANDARD_MSG.glob("*/msg/*.msg"))
        self.assertIn(pathlib.Path("nav_msgs/msg/Odometry"), covered)
        self.assertEqual(len(covered), len(list(STANDARD_IDL.glob("*/msg/*.idl"))), "an IDL file without its .msg")

    def test_mrtt_messages_match_their_one_source(self):
        self.assertEqual(rosidl_dds.check(SOURCE / "ros2", GENERATED), [])
        sources = {p.stem for p in (SOURCE / "ros2/mrtt_msgs/msg").glob("*.msg")}
        self.assertEqual({p.stem for p in (GENERATED / "mrtt_msgs/msg").glob("*.idl")}, sources)

    def test_the_ros2_messages_have_the_ros1_fields(self):
        # ROS 1's implicit Header is std_msgs/Header in ROS 2; otherwise the same fields, so the
        # two node families' messages convert alike.
        for ros2 in sorted((SOURCE / "ros2/mrtt_msgs/msg").glob("*.msg")):
            ros1 = SOURCE / "ros/msg" / ros2.name
            fields1, constants1 = rosidl_dds.parse_msg(ros1.read_text().replace("\nHeader ", "\nstd_msgs/Header "),
                                                       "mrtt_msgs", str(ros1))
            fields2, constants2 = rosidl_dds.parse_msg(ros2.read_text(), "mrtt_msgs", str(ros2))
            self.assertEqual(fields1, fields2, ros2.name)
            self.assertEqual(constants1, constants2, ros2.name)

    def test_the_generated_idl_is_rosidl_s(self):
        fields, constants = rosidl_dds.parse_msg("uint8 A=1\nstd_msgs/Header header\nTeam[] teams\n"
                                                 "float64[36] c\nstring[] names\n", "mrtt_msgs", "T.msg")
        idl = rosidl_dds.to_idl("mrtt_msgs", "T", fields, constants, "T.msg")
        self.assertIn("module mrtt_msgs { module msg { module dds_ {", idl)
        self.assertIn("module T_Constants {\n  const uint8 A = 1;\n};", idl)
        self.assertIn("@final struct T_ {\n  std_msgs::msg::dds_::Header_ header;\n"
                      "  sequence<mrtt_msgs::msg::dds_::Team_> teams;\n  double c[36];\n"
                      "  sequence<string> names;\n};", idl)
        self.assertIn('#include "mrtt_msgs/msg/Team.idl"\n#include "std_msgs/msg/Header.idl"', idl)

    def mutated(self, path, old, new):
        """The problems check() finds once `old` is replaced by `new` in a copy of IDL file `path`."""
        with tempfile.TemporaryDirectory() as root:
            shutil.copytree(STANDARD_IDL, root, dirs_exist_ok=True)
            idl = pathlib.Path(root, path)
            text = idl.read_text()
            self.assertIn(old, text)
            idl.write_text(text.replace(old, new))
            return rosidl_dds.check(STANDARD_MSG, root)

    def test_the_check_names_each_difference(self):
        odometry = "nav_msgs/msg/Odometry.idl"
        swapped = self.mutated(odometry, "string child_frame_id;\n  geometry_msgs::msg::dds_::PoseWithCovariance_ pose;",
                               "geometry_msgs::msg::dds_::PoseWithCovariance_ pose;\n  string child_frame_id;")
        self.assertEqual(len(swapped), 1)
        self.assertIn("Odometry.idl: member 1", swapped[0])
        self.assertEqual(len(self.mutated("builtin_interfaces/msg/Time.idl", "uint32 nanosec", "int32 nanosec")), 1)
        self.assertEqual(len(self.mutated("geometry_msgs/msg/PoseWithCovariance.idl", "covariance[36]", "covariance[9]")), 1)
        self.assertEqual(len(self.mutated("geometry_msgs/msg/Twist.idl", "Vector3_ angular", "Point_ angular")), 1)
        self.assertEqual(len(self.mutated("geometry_msgs/msg/Quaternion.idl", "  double w;\n", "")), 1)
        self.assertIn("not in module", self.mutated("std_msgs/msg/Header.idl", "module dds_", "module dds")[0])
        self.assertEqual(self.mutated("builtin_interfaces/msg/Time.idl", "int32 sec", "long sec"), [], "the same type")


if __name__ == "__main__":
    unittest.main()
