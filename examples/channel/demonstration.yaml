demonstration: cubes-into-channel
warehouse: warehouse.yaml
observations: [before.yaml, after-middle.yaml, after-end.yaml]
