# Snakemake picks this workflow profile up by itself (profiles/default/).
#
# A job killed mid-run (SIGKILL, a lost machine) leaves Snakemake's "incomplete"
# marks behind, and by default the next run refuses to start until told to
# rerun them. Every output here is written to a temporary file and renamed
# into place (model/io.py), so a marked file is either missing or a complete
# older version; rerunning its job is always the right repair.
rerun-incomplete: true

# The same kill leaves Snakemake's directory lock behind, with no process id
# to tell it is stale, and the next run stops until `--unlock`. The lock
# guards against two runs writing the same files at once; here that is benign,
# since every output is deterministic and replaced atomically, so both runs
# write the same bytes. A run that starts again should just finish.
nolock: true
