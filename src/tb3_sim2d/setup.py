from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["tb3_sim2d"], package_dir={"": "src"},
                                  package_data={"tb3_sim2d": ["core.pyi", "py.typed"]}))
