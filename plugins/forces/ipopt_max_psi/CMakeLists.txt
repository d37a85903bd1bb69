# Ipopt 3.11 (coinor-libipopt-dev) through pkg-config; MUMPS is its only linear solver here.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt>=3.11)
graspkit_add_plugin(graspkit_ipopt_max_psi
  SOURCES ipopt_max_psi.cpp max_psi_tnlp.cpp spatial_tnlp.cpp
  LIBRARIES graspkit::core PkgConfig::IPOPT)
