"""The Jazzy-only check: plain ros-* names count only when Jazzy pins pull them in."""

from gpsr_smach.jazzy_check import Distribution, installed, problems

JAZZY_SET = [
    Distribution("ros-jazzy-rclpy", "7.1.6", ("ros-rclpy==7.1.6",)),
    Distribution(
        "ros-rclpy",
        "7.1.6",
        ("ros-rcl~=9.2.8", 'ros-rmw-fastrtps-cpp~=8.4.3; extra == "fastrtps"'),
    ),
    Distribution("ros-rcl", "9.2.8", ()),
    Distribution("ros-rmw-fastrtps-cpp", "8.4.3", ()),
    Distribution("numpy", "2.4.6", ()),
]


def test_a_pure_jazzy_set_passes() -> None:
    assert problems(JAZZY_SET) == []


def test_another_distribution_prefix_is_reported() -> None:
    found = problems([*JAZZY_SET, Distribution("ros-kilted-rclpy", "9.0.0", ())])
    assert len(found) == 1 and "ros-kilted-rclpy" in found[0]


def test_a_plain_ros_package_nobody_jazzy_requires_is_reported() -> None:
    found = problems([*JAZZY_SET, Distribution("ros-nav-msgs", "6.0.0", ())])
    assert len(found) == 1 and "ros-nav-msgs" in found[0] and "not required" in found[0]


def test_a_kilted_version_under_a_jazzy_name_is_reported() -> None:
    mixed = [d if d.name != "ros-rcl" else Distribution("ros-rcl", "10.1.0", ()) for d in JAZZY_SET]
    found = problems(mixed)
    assert len(found) == 1 and "ros-rcl 10.1.0" in found[0]


def test_this_environment_has_only_jazzy() -> None:
    names = [d.name for d in installed()]
    assert "ros-jazzy-rclpy" in names
    assert problems(installed()) == []
