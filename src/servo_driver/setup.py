from glob import glob

from setuptools import find_packages, setup

package_name = "servo_driver"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    package_data={},
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
    ] + [("share/" + package_name + "/config", glob("config/*.yaml")), ("share/" + package_name + "/config/models", glob("config/models/*.yaml"))],
    install_requires=["setuptools"],
    zip_safe=False,
    maintainer="dance developers",
    maintainer_email="dance@example.org",
    description="The trajectory executor and safety filter, the Dynamixel backend, the MuJoCo backend; nodes dynamixel_driver and mujoco_sim.",
    license="Apache-2.0",
    entry_points={"console_scripts": ["mujoco_sim = servo_driver.mujoco_sim_node:main", "dynamixel_driver = servo_driver.dynamixel_driver_node:main"]},
)
