# Desktop side: plant, scenarios, closed-loop simulator, the rocketsim command.
