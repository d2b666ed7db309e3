"""Per-robot planning configurations (robots/NAME/robot.toml + generated sphere models), shipped as data."""
