demonstration: fragile
warehouse: warehouse.yaml
observations: [before.yaml, after-block1.yaml, after-glass.yaml, after-stick1.yaml, after-stick2.yaml]
