from setuptools import find_packages, setup

package_name = "music_analyzer"

setup(
    name=package_name,
    version="0.1.0",
    packages=find_packages(exclude=["test"]),
    package_data={"music_analyzer": ["models/*.npz"]},
    data_files=[
        ("share/ament_index/resource_index/packages", ["resource/" + package_name]),
        ("share/" + package_name, ["package.xml"]),
    ] + [],
    install_requires=["setuptools"],
    zip_safe=False,
    maintainer="dance developers",
    maintainer_email="dance@example.org",
    description="Audio loading, beat and downbeat tracking, the thirty GTZAN features, k-means structure; nodes music_analyzer and music_player.",
    license="Apache-2.0",
    entry_points={"console_scripts": ["music_analyzer = music_analyzer.analyzer_node:main", "music_player = music_analyzer.player_node:main",
                                    "music_listener = music_analyzer.listener_node:main"]},
)
