from glob import glob

from setuptools import find_packages, setup

package_name = "dance_description"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    package_data={"dance_description": ["robots/*/*.xml", "robots/*/*.urdf", "robots/*/*.yaml"]},
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
    ] + [("share/" + package_name + "/robots/humanoid20", glob("dance_description/robots/humanoid20/*"))],
    install_requires=["setuptools"],
    zip_safe=False,
    maintainer="dance developers",
    maintainer_email="dance@example.org",
    description="The dance humanoid: MJCF for MuJoCo, URDF for RViz, and the joint table (names, limits, speed limits, rest pose).",
    license="Apache-2.0",
    entry_points={"console_scripts": []},
)
