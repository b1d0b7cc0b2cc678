demonstration: cube-under-shelf
warehouse: warehouse.yaml
observations: [before.yaml, after.yaml]
