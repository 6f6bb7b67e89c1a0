format_version: 1
parameter_file: parameters_Fiedler_BMCSystBiol2016.tsv
problems:
- condition_files:
  - experimentalCondition_Fiedler_BMCSystBiol2016.tsv
  measurement_files:
  - measurementData_Fiedler_BMCSystBiol2016.tsv
  observable_files:
  - observables_Fiedler_BMCSystBiol2016.tsv
  sbml_files:
  - model_Fiedler_BMCSystBiol2016.xml
  visualization_files:
  - visualizationSpecification_Fiedler_BMCSystBiol2016.tsv
