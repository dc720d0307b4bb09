"""The compiler without ROS: it imports with rclpy (and the generated interfaces) made
unimportable, and ``python -m gpsr_smach.compiler "COMMAND"`` prints the plan machine."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from gpsr_smach.compiler import PlanCompiler
from gpsr_smach.compiler_cli import CompileOnlyError, CompileOnlySkillContext, main
from interpretation.tasks import TaskList
from states.errors import UnknownSkillError
from world_model.arena import load_arena
from world_model.world import WorldModel

ROOT = Path(__file__).resolve().parents[2]
#: Makes ROS unimportable in a child interpreter: `import rclpy` (or any rclpy.*) raises.
NO_ROS = """
import sys
for name in ("rclpy", "rclpy.node", "rclpy.action", "rclpy.callback_groups", "rclpy.executors",
             "rclpy.qos", "rclpy.task", "gpsr_interfaces", "gpsr_interfaces.action",
             "gpsr_interfaces.msg", "action_msgs", "action_msgs.msg"):
    sys.modules[name] = None
"""


def run_without_ros(code: str, *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-c", NO_ROS + code, *args], cwd=ROOT, capture_output=True,
                          text=True, timeout=120)


def test_the_guard_really_blocks_rclpy() -> None:
    done = run_without_ros("import rclpy.node")
    assert done.returncode != 0 and "ModuleNotFoundError" in done.stderr


def test_the_compiler_imports_without_rclpy() -> None:
    done = run_without_ros("import gpsr_smach.compiler, gpsr_smach.protocols, gpsr_smach.compiler_cli\n"
                           "print('rclpy' in sys.modules and sys.modules['rclpy'] is not None)")
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "False"


CLI = ("import runpy\nsys.argv = ['python -m gpsr_smach.compiler', *sys.argv[1:]]\n"
       "runpy.run_module('gpsr_smach.compiler', run_name='__main__', alter_sys=True)\n")


def test_the_cli_prints_the_machine_without_ros() -> None:
    done = run_without_ros(CLI, "find anna in the kitchen")
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert lines[0].startswith("PLAN <StateMachine>")
    assert any("STEP_1_FIND_PERSON_IN_ROOM <StateMachine>" in line for line in lines)
    assert any("FIND_PERSON <FindPeopleState>" in line for line in lines)


def test_the_cli_prints_the_interpreters_error_and_fails() -> None:
    done = run_without_ros(CLI, "fly the zeppelin to the moon")
    assert done.returncode == 1
    assert done.stdout == ""
    assert "not understood:" in done.stderr and "zeppelin" in done.stderr


def test_python_dash_m_runs_it() -> None:
    done = subprocess.run([sys.executable, "-m", "gpsr_smach.compiler", "--dot", "go to the kitchen"],
                          cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith('digraph "PLAN"') and done.stdout.rstrip().endswith("}")


def test_an_unreadable_arena_exits_2(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    assert main(["--arena", str(tmp_path / "none.yaml"), "go to the kitchen"]) == 2
    assert "none.yaml" in capsys.readouterr().err


def test_the_stand_in_builds_machines_and_refuses_to_run_them() -> None:
    ctx = CompileOnlySkillContext(WorldModel(load_arena("leipzig_2016")))
    plan = PlanCompiler(ctx).compile(TaskList.of([("go_to_location", ["kitchen"])]))
    assert "STEP_1_GO_TO_LOCATION" in plan.machine.get_children()
    with pytest.raises(CompileOnlyError):
        ctx.client("navigate")
    with pytest.raises(CompileOnlyError, match="Navigate action is not loaded"):
        ctx.action_type("navigate").Goal()
    with pytest.raises(UnknownSkillError):
        ctx.action_type("fly")
