demonstration: sticks-into-stepped-holes
warehouse: warehouse.yaml
observations: [before.yaml, after-1.yaml, after-2.yaml, after-3.yaml, after-4.yaml]
