demonstration: cube-between-plates
warehouse: warehouse.yaml
observations: [before.yaml, after.yaml]
