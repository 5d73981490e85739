from setuptools import find_packages, setup

package_name = "motion_library"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    package_data={"motion_library": ["clips/*.yaml"]},
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
    ] + [],
    install_requires=["setuptools"],
    zip_safe=False,
    maintainer="dance developers",
    maintainer_email="dance@example.org",
    description="Clip format and loader, forward kinematics, motion features and beats, the default clip library; node motion_library.",
    license="Apache-2.0",
    entry_points={"console_scripts": ["motion_library = motion_library.library_node:main"]},
)
