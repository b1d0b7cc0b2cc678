demonstration: stick-into-blind-hole
warehouse: warehouse.yaml
observations: [before.yaml, after.yaml]
