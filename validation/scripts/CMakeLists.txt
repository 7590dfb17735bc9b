# The figure scripts of scripts/plots/ on synthetic report files (no simulation, a few seconds).
add_test(NAME PlotScripts.SyntheticReportsGiveFiguresAndTables
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plots_test.py ${GSPH_SOURCE_DIR}/scripts)
set_tests_properties(PlotScripts.SyntheticReportsGiveFiguresAndTables PROPERTIES LABELS unit TIMEOUT 120)
