"""Jobs: what users run (fly, campaign, delay test, session, ...), each built on `cosim.run`."""
