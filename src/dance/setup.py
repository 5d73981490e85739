from glob import glob

from setuptools import find_packages, setup

package_name = "dance"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    package_data={"dance": ["songs/*.ogg", "songs/*.json"]},
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
    ] + [("share/" + package_name + "/launch", glob("launch/*.py")), ("share/" + package_name + "/config", glob("config/*.yaml")), ("share/" + package_name + "/songs", glob("dance/songs/*.ogg"))],
    install_requires=["setuptools"],
    zip_safe=False,
    maintainer="dance developers",
    maintainer_email="dance@example.org",
    description="Bringup: the launch file, configuration, the ROS-free dance command line and the bundled default song.",
    license="Apache-2.0",
    entry_points={"console_scripts": ["dance = dance.cli:main"]},
)
