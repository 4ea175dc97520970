# paper/scripts: the report's generators, each a program over report_support (paper/lib): the
# tables (table1 ... table5; Table 2 holds the pipeline's own CPU times), the ledger, the numbers
# the text quotes, and the data of Fig. 15.
foreach(program table1 table2 table3 table4 table5 ledger numbers best_orders)
  add_executable(${program} ${program}.cpp)
  target_link_libraries(${program} PRIVATE report_support program_harness)
endforeach()
