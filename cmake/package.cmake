# cpack -G DEB (scripts/package): drivesweep_VERSION_ARCH.deb holding what cmake --install
# installs (the program, its man page and bash completion, plot.py, the schema, the example
# studies with their logs and parts, the calculator's template), under /usr.

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME drivesweep)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT
    "drivesweep maintainers <maintainers@users.noreply.drivesweep.example>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "sweep, rank and simulate robot drivetrain designs")
# The long description, in lines of under 80 columns as Debian's control files want them.
set(CPACK_PACKAGE_DESCRIPTION
    "drivesweep designs the drivetrain of a small ground robot (wheels, belts\n"
    "and pulleys, gearbox, motor and battery) from a JSON study: it sweeps a grid\n"
    "of designs or searches it with NLopt, keeps those that meet the study's\n"
    "limits, ranks them by its objective, and writes results.csv, results.json\n"
    "and a design review (report.md, plots). It also simulates one design as the\n"
    "old shear-force calculator did, imports that calculator's input template,\n"
    "and fits a design's unmeasured parameters to logged sprints.")
string(JOIN "" CPACK_PACKAGE_DESCRIPTION ${CPACK_PACKAGE_DESCRIPTION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# What the program needs to run: the shared libraries dpkg-shlibdeps finds in it (libnlopt0 for
# the searches and fits; CLI11 and nlohmann-json are header-only), python3 with matplotlib for
# the plots (plot.py), and Chart.js for report.html (run --html inlines libjs-chart.js's file).
# tests/package_check.sh compares the libraries with dpkg-shlibdeps'.
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libc6 (>= 2.34), libgcc-s1 (>= 3.0), libnlopt0 (>= 2.7.0), libstdc++6 (>= 11), "
    "python3, python3-matplotlib, libjs-chart.js")
string(JOIN "" CPACK_DEBIAN_PACKAGE_DEPENDS ${CPACK_DEBIAN_PACKAGE_DEPENDS})
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS OFF)
include(CPack)
