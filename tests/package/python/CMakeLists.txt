# A consumer project for scripts/test_package.sh: the UR5's Python module from the installed kingen
# (kingen_add_kinematics PYTHON), installed with its stub into the prefix's lib/python3.X/site-packages, the layout a
# virtual environment has; the test then imports it with PYTHONPATH=<prefix>/lib/python3.X/site-packages.
cmake_minimum_required(VERSION 3.18)
project(kingen_python CXX)

find_package(kingen REQUIRED)
find_package(Python3 3.7 REQUIRED COMPONENTS Interpreter Development.Module)
set(UR5_SPEC "" CACHE FILEPATH "kingen spec of the arm")
kingen_add_kinematics(ur5_python SPEC "${UR5_SPEC}" NAME ur5 PYTHON
                      PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
