demonstration: cube-into-tall-corner
warehouse: warehouse.yaml
observations: [before.yaml, after.yaml]
