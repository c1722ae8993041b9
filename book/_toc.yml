format: jb-book
root: intro
parts:
  - caption: Method
    chapters:
      - file: method
  - caption: Replication
    chapters:
      - file: ch4_modal
      - file: ch5_contact
      - file: ch6_contact_stiffness
      - file: ch7_stability
      - file: ch8_parametric
  - caption: Beyond the thesis
    chapters:
      - file: beyond
      - file: convergence
      - file: explore
  - caption: Record
    chapters:
      - file: scorecard
      - file: conclusions
      - file: deviations
      - file: readings
  - caption: References
    chapters:
      - file: bibliography
