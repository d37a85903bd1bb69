# One folder per plugin: plugins/<stage>/<name>/. Each depends on interfaces/ and core/ only.
add_subdirectory(contacts/fixed)
add_subdirectory(forces/pinv_polygon)
add_subdirectory(index/contact_margin)
add_subdirectory(forces/exact_max_psi)
add_subdirectory(forces/ipopt_max_psi)
add_subdirectory(forces/nlopt_max_psi)
add_subdirectory(ik/analytic)
add_subdirectory(ik/nlopt)
