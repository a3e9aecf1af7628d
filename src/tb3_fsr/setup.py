from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["tb3_fsr"], package_dir={"": "src"},
                                  package_data={"tb3_fsr": ["core.pyi", "py.typed"]}))
