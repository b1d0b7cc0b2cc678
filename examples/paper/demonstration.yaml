demonstration: castle-block-stick
warehouse: warehouse.yaml
observations: [before.yaml, after-castle.yaml, after-block.yaml, after-stick.yaml]
