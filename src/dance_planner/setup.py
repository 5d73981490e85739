from setuptools import find_packages, setup

package_name = "dance_planner"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    package_data={},
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
    ] + [],
    install_requires=["setuptools"],
    zip_safe=False,
    maintainer="dance developers",
    maintainer_email="dance@example.org",
    description="The mapping criteria, exact and fast solvers, baselines, trajectory synthesis; node dance_planner.",
    license="Apache-2.0",
    entry_points={"console_scripts": ["dance_planner = dance_planner.planner_node:main",
                                      "online_planner = dance_planner.online_planner_node:main"]},
)
