# Field layout of refbox game benchmark_001 (shared/data/refbox-2019-games), 2019 rules.
machines:
  C-BS: {zone: C_Z44, rotation: 90}
  C-CS1: {zone: M_Z67, rotation: 180}
  C-CS2: {zone: C_Z26, rotation: 225}
  C-DS: {zone: C_Z58, rotation: 180}
  C-RS1: {zone: C_Z63, rotation: 90}
  C-RS2: {zone: M_Z24, rotation: 0}
  C-SS: {zone: C_Z53, rotation: 270}
  M-BS: {zone: M_Z44, rotation: 90}
  M-CS1: {zone: C_Z67, rotation: 0}
  M-CS2: {zone: M_Z26, rotation: 315}
  M-DS: {zone: M_Z58, rotation: 0}
  M-RS1: {zone: M_Z63, rotation: 90}
  M-RS2: {zone: C_Z24, rotation: 180}
  M-SS: {zone: M_Z53, rotation: 270}
