demonstration: stick-into-tilted-jig
warehouse: warehouse.yaml
observations: [before.yaml, after.yaml]
