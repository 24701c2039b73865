"""A campaign's parts below the job: its spec (`spec`) and one run (`job`); the executor and
the command are `cosim.jobs.campaign`, the report `cosim.report`."""
