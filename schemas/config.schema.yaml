$schema: "https://json-schema.org/draft/2020-12/schema"
description: diskimpact workflow configuration (config.yaml)
type: object
required: [profile, profiles]
additionalProperties: false
properties:
  profile:
    type: string
    description: name of the profile under `profiles` to run
  results:
    type: [string, "null"]
    description: output folder; null takes the profile's own
  profiles:
    type: object
    minProperties: 1
    additionalProperties:
      $ref: "#/$defs/profile"

$defs:
  velocity:
    type: number
    exclusiveMinimum: 0
    exclusiveMaximum: 1
  velocities:
    type: array
    minItems: 1
    uniqueItems: true
    items: {$ref: "#/$defs/velocity"}
  radius:
    type: integer
    minimum: 3
  modes:
    type: integer
    enum: [437, 1189]
  profile:
    type: object
    required: [results, cor_vs_velocity, force_vs_compression, contact_time, temperature_sweep, a_vs_b]
    additionalProperties: false
    properties:
      results: {type: string}
      cor_vs_velocity:
        type: object
        required: [velocities, model_a_radius, model_b_modes]
        additionalProperties: false
        properties:
          velocities: {$ref: "#/$defs/velocities"}
          model_a_radius: {$ref: "#/$defs/radius"}
          model_b_modes:
            type: array
            minItems: 1
            uniqueItems: true
            items: {$ref: "#/$defs/modes"}
      force_vs_compression:
        type: object
        required: [velocities, model_b_modes]
        additionalProperties: false
        properties:
          velocities: {$ref: "#/$defs/velocities"}
          model_b_modes: {$ref: "#/$defs/modes"}
      contact_time:
        type: object
        required: [radii, velocities, dt]
        additionalProperties: false
        properties:
          dt: {type: number, exclusiveMinimum: 0, description: "model A time step, sqrt(m/kappa)"}
          radii:
            type: array
            minItems: 2
            uniqueItems: true
            items: {$ref: "#/$defs/radius"}
          velocities: {$ref: "#/$defs/velocities"}
      temperature_sweep:
        type: object
        required: [model_a_radius, model_a_dt, model_b_modes, temperatures, velocities,
                   low_velocities, samples, deformed_example]
        additionalProperties: false
        properties:
          model_a_dt: {type: number, exclusiveMinimum: 0}
          model_a_radius: {$ref: "#/$defs/radius"}
          model_b_modes: {$ref: "#/$defs/modes"}
          temperatures:
            type: array
            minItems: 2
            uniqueItems: true
            items: {type: number, exclusiveMinimum: 0}
          velocities: {$ref: "#/$defs/velocities"}
          low_velocities: {$ref: "#/$defs/velocities"}
          samples: {type: integer, minimum: 2}
          deformed_example:
            type: object
            required: [temperature, velocity, seed]
            additionalProperties: false
            properties:
              temperature: {type: number, minimum: 0}
              velocity: {$ref: "#/$defs/velocity"}
              seed: {type: integer, minimum: 1}
      a_vs_b:
        type: object
        required: [velocities, model_a_radii, model_a_wall_decays, model_a_lattice_angles,
                   model_b_modes, model_b_wall_decays, model_b_dt]
        additionalProperties: false
        properties:
          velocities: {$ref: "#/$defs/velocities"}
          model_a_radii:
            type: array
            minItems: 2
            uniqueItems: true
            items: {$ref: "#/$defs/radius"}
          model_a_wall_decays:
            type: array
            uniqueItems: true
            items: {type: number, exclusiveMinimum: 0}
          model_a_lattice_angles:
            type: array
            uniqueItems: true
            items: {type: number, minimum: -180, maximum: 180}
          model_b_modes: {$ref: "#/$defs/modes"}
          model_b_wall_decays:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: number, exclusiveMinimum: 0}
          model_b_dt: {type: number, exclusiveMinimum: 0}
