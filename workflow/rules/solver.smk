# The wheelsim solver, built from solver/ with its Makefile (C compiler and libm only).
#
# The binary is rebuilt when a source, header or the Makefile is newer. It is an ancient()
# input of the evaluations: rebuilding it never reruns a finished evaluation; evaluations
# are keyed on `wheelsim --version` instead, whose hash covers the sources and the flags.


rule build_solver:
    input:
        sources=solver_sources,
    output:
        solver="solver/build/wheelsim",
    log:
        "results/logs/build_solver/make.log",
    shell:
        "make -C solver > {log} 2>&1"
