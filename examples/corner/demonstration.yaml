demonstration: cube-into-corner
warehouse: warehouse.yaml
observations: [before.yaml, after.yaml]
