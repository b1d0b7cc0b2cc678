demonstration: slide-to-wall
warehouse: warehouse.yaml
observations: [before.yaml, after-slide.yaml, after-cube.yaml]
