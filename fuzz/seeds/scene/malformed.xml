<scene version="0.6.0"><shape type="rectangle"><transform name="toWorld"><matrix value="1 0 0 0 0 1 0 0 0 0 1 0"/></transform>
