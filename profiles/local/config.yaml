# snakemake --profile profiles/local : this 2-core machine, one impact per core.
cores: 2
printshellcmds: false
keep-going: false
rerun-incomplete: true
