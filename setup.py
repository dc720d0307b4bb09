"""ament_python entry for colcon: the metadata lives in pyproject.toml.

colcon's ament_python build runs setup.py; this adds only what a ROS 2
install needs beyond a pip install: the ament index marker and package.xml.
"""

import setuptools


class _Distribution(setuptools.Distribution):
    """Keeps ``python_requires`` a string after reading pyproject.toml.

    colcon reads the distribution's options back as Python literals, which a
    packaging ``SpecifierSet`` is not.
    """

    def parse_config_files(self, *args, **kwargs):  # type: ignore[no-untyped-def]
        super().parse_config_files(*args, **kwargs)
        for holder in (self, self.metadata):
            value = getattr(holder, "python_requires", None)
            if value is not None:
                holder.python_requires = str(value)


setuptools.setup(
    distclass=_Distribution,
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/gpsr_smach"]),
        ("share/gpsr_smach", ["package.xml"]),
    ],
)
