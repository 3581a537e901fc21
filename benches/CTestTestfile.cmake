# CMake generated Testfile for 
# Source directory: /work/main/benches
# Build directory: /work/main/benches
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
