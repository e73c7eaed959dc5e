# snakemake --profile profiles/local : this 2-core machine, one impact per core. `make reproduce`
# runs with it: after a kill, rerun-incomplete reruns the jobs that were cut off (their outputs
# are marked incomplete), and the Makefile clears the lock the killed run left.
cores: 2
printshellcmds: false
keep-going: false
rerun-incomplete: true
