demonstration: tight-fit
warehouse: warehouse.yaml
observations: [before.yaml, after-block1.yaml, after-block2.yaml, after-stick.yaml, after-pin.yaml]
